manifold_module(scan SOURCES laser_scan.cpp no_echo.cpp DEPS manifold::geometry)

manifold_module(scan SOURCES laser_scan.cpp DEPS manifold::geometry)

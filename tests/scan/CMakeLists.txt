manifold_test(scan_test SOURCES laser_scan_test.cpp DEPS manifold::scan)

manifold_test(scan_test SOURCES laser_scan_test.cpp DEPS manifold::scan)
manifold_test(scan_no_echo_test SOURCES no_echo_test.cpp DEPS manifold::scan)

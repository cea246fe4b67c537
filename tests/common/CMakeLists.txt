manifold_test(common_test SOURCES result_test.cpp DEPS manifold::common)

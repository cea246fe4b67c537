manifold_test(geometry_test SOURCES se2_test.cpp covariance_test.cpp DEPS manifold::geometry)

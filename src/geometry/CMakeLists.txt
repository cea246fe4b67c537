manifold_module(geometry SOURCES se2.cpp covariance.cpp DEPS manifold::common Eigen3::Eigen)

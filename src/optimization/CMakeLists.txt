# optimization: pose-graph optimisation of one component (linear initialisation, then Ceres).
# Ceres stays private: only the .cpp files include it.
manifold_module(optimization SOURCES pose_graph_optimizer.cpp initialization.cpp
                DEPS manifold::common manifold::graph manifold::geometry Eigen3::Eigen)
target_link_libraries(manifold_optimization PRIVATE Ceres::ceres)

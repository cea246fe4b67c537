# slam: the per-robot pipeline of the paper and loop closing / merging. Single-threaded and
# synchronous.
manifold_module(slam
  SOURCES robot_slam.cpp loop_closure.cpp
  DEPS manifold::common manifold::geometry manifold::scan manifold::matching manifold::graph
       manifold::optimization Eigen3::Eigen)

# slam: the per-robot pipeline of the paper, loop closing / merging, and victims from the victim
# sensor's parts. Single-threaded and synchronous.
manifold_module(slam
  SOURCES robot_slam.cpp loop_closure.cpp victim_parts.cpp step_prior.cpp path_uncertainty.cpp closure_search.cpp
          scan_to_map.cpp online_refit.cpp
  DEPS manifold::common manifold::geometry manifold::scan manifold::matching manifold::graph
       manifold::optimization Eigen3::Eigen)

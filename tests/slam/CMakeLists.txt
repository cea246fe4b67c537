manifold_test(slam_robot_slam_test SOURCES robot_slam_test.cpp
              DEPS manifold::slam manifold::test_support)
manifold_test(slam_loop_closure_test SOURCES loop_closure_test.cpp
              DEPS manifold::slam manifold::test_support)
manifold_test(slam_victim_parts_test SOURCES victim_parts_test.cpp
              DEPS manifold::slam manifold::sim manifold::sim_config)
# Issue 12's failure modes of the front end and the input, on synthetic worlds (the replay ones
# end to end through station::Replay).
manifold_test(slam_failure_modes_test SOURCES failure_modes_test.cpp
              DEPS manifold::slam manifold::station manifold::test_support)
manifold_test(slam_closure_search_test SOURCES closure_search_test.cpp
              DEPS manifold::slam)
manifold_test(slam_path_uncertainty_test SOURCES path_uncertainty_test.cpp
              DEPS manifold::slam)
manifold_test(slam_online_refit_test SOURCES online_refit_test.cpp
              DEPS manifold::slam)
manifold_test(slam_scan_to_map_test SOURCES scan_to_map_test.cpp
              DEPS manifold::slam)

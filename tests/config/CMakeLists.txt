# Loading and validating every configuration (SLAM, simulator, worlds, missions).
foreach(t slam_config sim_config world_config mission_config round_trip)
  manifold_test(config_${t}_test SOURCES ${t}_test.cpp DEPS manifold::config manifold::sim_config manifold::test_support)
endforeach()

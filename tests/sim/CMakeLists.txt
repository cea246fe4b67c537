# The simulator core: world queries, kinematics, collisions, sensors, reproducibility.
manifold_test(sim_test
  SOURCES world_test.cpp kinematics_test.cpp collision_test.cpp laser_test.cpp
          dead_reckoning_test.cpp landmark_sensor_test.cpp simulation_test.cpp
  DEPS manifold::sim)
manifold_benchmark(sim_benchmark
  SOURCES ${PROJECT_SOURCE_DIR}/tests/benchmarks/sim_benchmark.cpp
  DEPS manifold::sim manifold::sim_config)
# The truth writer (a leaf over sim and io): names checked as the station checks them.
manifold_test(sim_truth_files_test SOURCES truth_files_test.cpp
  DEPS manifold::sim_truth manifold::test_support)

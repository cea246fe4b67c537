# Integration tests over real loopback TCP on ephemeral ports, and the host unit tests.
manifold_test(sim_server_test SOURCES server_test.cpp host_test.cpp dialect_host_test.cpp
              test_client.cpp
              DEPS manifold::sim_server manifold::sim_truth manifold::sim_config manifold::test_support)
manifold_test(sim_server_cli_test SOURCES cli_test.cpp test_client.cpp
              DEPS manifold::sim_server manifold::sim_config manifold::test_support)
add_dependencies(sim_server_cli_test manifold)
manifold_benchmark(sim_server_benchmark
  SOURCES ${PROJECT_SOURCE_DIR}/tests/benchmarks/sim_server_benchmark.cpp
  DEPS manifold::sim_server manifold::sim_config)

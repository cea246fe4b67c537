manifold_test(usarsim_test
  SOURCES framer_test.cpp segments_test.cpp numbers_test.cpp frames_test.cpp messages_test.cpp
          readings_test.cpp malformed_test.cpp laser_test.cpp dialect_test.cpp session_fixtures_test.cpp
  DEPS manifold::usarsim)
manifold_benchmark(usarsim_benchmark SOURCES ${PROJECT_SOURCE_DIR}/tests/benchmarks/usarsim_benchmark.cpp DEPS manifold::usarsim)

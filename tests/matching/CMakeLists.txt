manifold_test(matching_test
  SOURCES prepared_scan_test.cpp weighted_scan_matcher_test.cpp correlative_matcher_test.cpp
          branch_bound_matcher_test.cpp local_map_test.cpp
  DEPS manifold::matching manifold::test_support)
manifold_benchmark(matching_benchmark
  SOURCES ${PROJECT_SOURCE_DIR}/tests/benchmarks/matching_benchmark.cpp
  DEPS manifold::matching manifold::test_support ZLIB::ZLIB)

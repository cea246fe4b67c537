# Metrics against references and truth.
manifold_test(evaluation_test SOURCES trajectory_metrics_test.cpp map_quality_test.cpp
              map_sharpness_test.cpp
              DEPS manifold::evaluation manifold::mapping manifold::test_support)
manifold_test(evaluation_export_test SOURCES landmark_score_test.cpp cleared_score_test.cpp
              cleared_truth_test.cpp
              DEPS manifold::evaluation manifold::io manifold::test_support)
manifold_benchmark(export_benchmark SOURCES ${PROJECT_SOURCE_DIR}/tests/benchmarks/export_benchmark.cpp
                   DEPS manifold::evaluation manifold::io manifold::mapping manifold::station)

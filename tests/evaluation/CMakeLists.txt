# Metrics against references and truth.
manifold_test(evaluation_test SOURCES trajectory_metrics_test.cpp map_quality_test.cpp
              DEPS manifold::evaluation manifold::mapping manifold::test_support)

manifold_test(optimization_test SOURCES pose_graph_optimizer_test.cpp initialization_test.cpp
              DEPS manifold::optimization manifold::io)
manifold_benchmark(posegraph_benchmark
                   SOURCES ${PROJECT_SOURCE_DIR}/tests/benchmarks/posegraph_benchmark.cpp
                   DEPS manifold::optimization manifold::io)

manifold_test(mapping_test SOURCES render_test.cpp map_image_test.cpp
              DEPS manifold::mapping manifold::test_support)
manifold_benchmark(mapping_benchmark SOURCES ${PROJECT_SOURCE_DIR}/tests/benchmarks/mapping_benchmark.cpp
                   DEPS manifold::mapping manifold::test_support)

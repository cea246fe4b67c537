manifold_test(mapping_test SOURCES render_test.cpp map_image_test.cpp
              DEPS manifold::mapping manifold::test_support)
manifold_test(mapping_export_test SOURCES cleared_area_test.cpp jury_layer_test.cpp
              annotated_map_test.cpp label_placement_test.cpp victim_merge_test.cpp DEPS manifold::mapping)
manifold_benchmark(mapping_benchmark SOURCES ${PROJECT_SOURCE_DIR}/tests/benchmarks/mapping_benchmark.cpp
                   DEPS manifold::mapping manifold::test_support)

if(NOT TARGET manifold_mapping)
  return()
endif()
manifold_test(mapping_test SOURCES render_test.cpp map_image_test.cpp DEPS manifold::mapping)
manifold_benchmark(mapping_benchmark SOURCES ${PROJECT_SOURCE_DIR}/tests/benchmarks/mapping_benchmark.cpp
                   DEPS manifold::mapping)

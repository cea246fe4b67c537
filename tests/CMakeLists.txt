include(GoogleTest)

# Where the shared benchmark data lives; tests skip, saying why, when it is absent.
set(MANIFOLD_DATASETS_DIR "${PROJECT_SOURCE_DIR}/../shared/datasets" CACHE PATH "Public benchmark logs")
set(MANIFOLD_USARSIM_SAMPLES_DIR "${PROJECT_SOURCE_DIR}/../shared/usarsim/samples" CACHE PATH "USARSim sample lines")

# manifold_test(NAME SOURCES ... DEPS ...): one gtest executable, its cases listed by ctest.
function(manifold_test name)
  cmake_parse_arguments(T "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_DEPS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    MANIFOLD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MANIFOLD_DATASETS_DIR="${MANIFOLD_DATASETS_DIR}"
    MANIFOLD_USARSIM_SAMPLES_DIR="${MANIFOLD_USARSIM_SAMPLES_DIR}"
    MANIFOLD_BINARY="$<TARGET_FILE:manifold>")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

# manifold_benchmark(NAME SOURCES ... DEPS ...): a Google Benchmark program (not a test).
# The calling folder is on the include path (for its test support headers). Not built when
# MANIFOLD_BUILD_BENCHMARKS is off (the sanitizer builds).
function(manifold_benchmark name)
  if(NOT MANIFOLD_BUILD_BENCHMARKS)
    return()
  endif()
  cmake_parse_arguments(B "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${B_DEPS} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE
    MANIFOLD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MANIFOLD_DATASETS_DIR="${MANIFOLD_DATASETS_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/benchmarks)
endfunction()

# The layering: every #include against the declared DEPS, no cycle (README.md, Layout).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME Layers.IncludesFollowTheDeclaredDependencies
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_layers.py
                   ${PROJECT_SOURCE_DIR})
endif()

add_subdirectory(support)
foreach(dir common geometry scan grid matching graph optimization slam mapping exploration usarsim
            usarsim_client sim sim_server io config evaluation web station app fuzz)
  add_subdirectory(${dir})
endforeach()

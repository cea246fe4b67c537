include(GoogleTest)

# Where the shared benchmark data lives; tests skip, saying why, when it is absent.
set(MANIFOLD_DATASETS_DIR "${PROJECT_SOURCE_DIR}/../shared/datasets" CACHE PATH "Public benchmark logs")
set(MANIFOLD_USARSIM_SAMPLES_DIR "${PROJECT_SOURCE_DIR}/../shared/usarsim/samples" CACHE PATH "USARSim sample lines")

# The test programs' own code is built at -O1 (the libraries they test keep the build type's
# optimisation) with one precompiled header shared by all of them: gtest and the standard
# headers most test files include. Parsing gtest and code generation at -O3 were most of a test
# file's compile time (tests/usarsim/messages_test.cpp: 6.6-7.5 s at -O3, 4.8 s at -O1; 4.0 s
# of parsing without the header, 1.8 s with it), and CI builds the tests twice.
set(MANIFOLD_TEST_DEFINITIONS
  MANIFOLD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MANIFOLD_DATASETS_DIR="${MANIFOLD_DATASETS_DIR}"
  MANIFOLD_USARSIM_SAMPLES_DIR="${MANIFOLD_USARSIM_SAMPLES_DIR}"
  MANIFOLD_BINARY="$<TARGET_FILE:manifold>")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp "// Owns the test programs' precompiled header.\n")
add_library(manifold_test_pch OBJECT ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp)
target_link_libraries(manifold_test_pch PRIVATE GTest::gtest)
target_compile_definitions(manifold_test_pch PRIVATE ${MANIFOLD_TEST_DEFINITIONS})
# GCC 12 at -O1 warns of out-of-bounds copies inside std::string's operator+ that cannot happen
# (-Warray-bounds, -Wrestrict, -Wstringop-overflow false positives, GCC bugs 105329, 105651): off for test code.
set(MANIFOLD_TEST_OPTIONS -O1 "$<$<CXX_COMPILER_ID:GNU>:-Wno-array-bounds;-Wno-restrict;-Wno-stringop-overflow>")
target_compile_options(manifold_test_pch PRIVATE ${MANIFOLD_TEST_OPTIONS})
target_precompile_headers(manifold_test_pch PRIVATE
  <gtest/gtest.h> <algorithm> <chrono> <cmath> <cstdio> <filesystem> <fstream> <functional>
  <memory> <numbers> <random> <sstream> <string> <thread> <vector>)

# manifold_test(NAME SOURCES ... DEPS ... [LABELS ...]): one gtest executable, its cases listed
# by ctest (with the labels: `slow` ones are left out of the sanitizer stage, ctest -LE slow).
function(manifold_test name)
  cmake_parse_arguments(T "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_DEPS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE ${MANIFOLD_TEST_DEFINITIONS})
  target_compile_options(${name} PRIVATE ${MANIFOLD_TEST_OPTIONS})
  target_precompile_headers(${name} REUSE_FROM manifold_test_pch)
  set(properties)
  if(T_LABELS)
    set(properties PROPERTIES LABELS "${T_LABELS}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} ${properties})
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

cmake_minimum_required(VERSION 3.25)
project(manifold VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MANIFOLD_BUILD_TESTS "Build tests" ON)
option(MANIFOLD_BUILD_BENCHMARKS "Build the benchmark programs (with the tests)" ON)
set(MANIFOLD_SANITIZE "" CACHE STRING "Sanitizers to build with: '', 'address,undefined' or 'thread'")
option(MANIFOLD_FUZZ "Build libFuzzer targets (needs clang)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(MANIFOLD_SANITIZE)
  # -O1 -g1 (after the build type's -O2 -g, so they win): half the compile time of the sanitizer
  # builds in CI (measured: mission.cpp 36 s -> 19 s under ASan), line numbers kept in reports.
  add_compile_options(-fsanitize=${MANIFOLD_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all
                      -O1 -g1)
  add_link_options(-fsanitize=${MANIFOLD_SANITIZE})
endif()

find_package(Boost 1.74 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(yaml-cpp REQUIRED)
find_package(Ceres REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
find_package(TIFF REQUIRED)
# libgeotiff (Debian libgeotiff-dev) ships neither a CMake config nor a pkg-config file.
find_path(GEOTIFF_INCLUDE_DIR geotiffio.h PATH_SUFFIXES geotiff REQUIRED)
find_library(GEOTIFF_LIBRARY NAMES geotiff REQUIRED)
add_library(GeoTIFF::GeoTIFF UNKNOWN IMPORTED)
set_target_properties(GeoTIFF::GeoTIFF PROPERTIES IMPORTED_LOCATION ${GEOTIFF_LIBRARY}
                      INTERFACE_INCLUDE_DIRECTORIES ${GEOTIFF_INCLUDE_DIR}
                      INTERFACE_LINK_LIBRARIES TIFF::TIFF)

# manifold_module(NAME SOURCES ... DEPS ...): one library per src/ folder; it links only
# what it may use (ARCHITECTURE.md), so a wrong include fails to build.
function(manifold_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_library(manifold_${name} STATIC ${M_SOURCES})
  add_library(manifold::${name} ALIAS manifold_${name})
  target_include_directories(manifold_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(manifold_${name} PUBLIC ${M_DEPS})
endfunction()

# Modules. Each folder declares the modules it links (DEPS), so a wrong include fails to build;
# scripts/check_layers.py checks the #include lines against the DEPS and refuses cycles. The
# order below is only the order CMake reads them in.
foreach(module common geometry scan grid matching graph optimization slam mapping exploration
               usarsim sim io config evaluation web station)
  add_subdirectory(src/${module})
endforeach()

add_subdirectory(app)

if(MANIFOLD_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests)
endif()

# libFuzzer targets, built only with -DMANIFOLD_FUZZ=ON and clang (see scripts/fuzz.sh, which
# also passes -DMANIFOLD_SANITIZE=address,undefined so every library runs under ASan/UBSan):
#   usarsim_fuzz         the codec (framer, parser, decoder, encoder, dialects)
#   station_intake_fuzz  lines -> station StreamDecoder -> RobotTracks / slam::RobotSlam
#   carmen_fuzz          the CARMEN reader and what replay measures of a log
#   session_log_fuzz     the session-log reader, its writer's round trip, replay's source
#   config_fuzz          world, SLAM, mission and simulator config loading
# Each is its own target: scripts/fuzz.sh builds only the one it runs.
if(MANIFOLD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MANIFOLD_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
  endif()
  # Coverage instrumentation for the code under test; the fuzzer runtime links into the target.
  foreach(lib manifold_usarsim manifold_slam manifold_grid manifold_io manifold_config
              manifold_sim manifold_sim_config)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
  # The station's intake, compiled here on its own: linking manifold::station would build the
  # whole station (web server, missions) for five of its sources.
  add_library(manifold_fuzz_intake STATIC
              ${PROJECT_SOURCE_DIR}/src/station/stream_decoder.cpp
              ${PROJECT_SOURCE_DIR}/src/station/reading_validator.cpp
              ${PROJECT_SOURCE_DIR}/src/station/robot_tracks.cpp
              ${PROJECT_SOURCE_DIR}/src/station/recent_poses.cpp
              ${PROJECT_SOURCE_DIR}/src/station/scan_source.cpp)
  target_include_directories(manifold_fuzz_intake PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(manifold_fuzz_intake PUBLIC manifold::usarsim manifold::slam
                        manifold::graph manifold::io)
  target_compile_options(manifold_fuzz_intake PRIVATE -fsanitize=fuzzer-no-link)

  function(manifold_fuzzer name)
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE ${ARGN})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined
                           -fno-omit-frame-pointer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  endfunction()
  manifold_fuzzer(usarsim_fuzz manifold::usarsim)
  manifold_fuzzer(station_intake_fuzz manifold_fuzz_intake manifold::config)
  manifold_fuzzer(carmen_fuzz manifold::io)
  manifold_fuzzer(session_log_fuzz manifold_fuzz_intake manifold::io)
  manifold_fuzzer(config_fuzz manifold::config manifold::sim_config)
endif()

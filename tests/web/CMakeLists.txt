if(NOT TARGET manifold_web)
  return()
endif()
# The pure parts of the web view: JSON, actions, security checks, map images, the page.
manifold_test(web_test
  SOURCES json_test.cpp view_json_test.cpp action_test.cpp auth_test.cpp endpoint_test.cpp
          map_image_test.cpp assets_test.cpp frame_test.cpp
  DEPS manifold::web ${OpenCV_LIBS})
# The server over loopback sockets, fed by a fake station, watched by the tests' own WebSocket
# client (threads: also run under ThreadSanitizer).
add_library(web_test_support STATIC ws_client.cpp fake_station.cpp)
target_link_libraries(web_test_support PUBLIC manifold::web manifold::test_support)
target_include_directories(web_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Headless Chromium over its DevTools protocol (also for the live-mission browser test in
# tests/station).
add_library(web_browser_support STATIC chromium.cpp)
target_link_libraries(web_browser_support PUBLIC web_test_support)
manifold_test(web_server_test SOURCES server_test.cpp DEPS manifold::web web_test_support)
add_executable(web_fake_station fake_station_main.cpp)
target_link_libraries(web_fake_station PRIVATE web_test_support)
# The page in headless Chromium (skipped, saying why, where Chromium is absent); left out of the
# sanitizer stage (ctest -LE slow) like the live-mission browser test in tests/station.
manifold_test(web_browser_test SOURCES browser_test.cpp
              DEPS manifold::web web_browser_support ${OpenCV_LIBS}
              LABELS slow)
# What the web view costs: 32 robots, two viewers (a program, not a test).
manifold_benchmark(web_benchmark SOURCES ${PROJECT_SOURCE_DIR}/tests/benchmarks/web_benchmark.cpp
                   DEPS manifold::web web_test_support ${OpenCV_LIBS})
# Viewers of a running station's page, for scripts/mission_bench.sh viewers (a program, not a
# test).
if(MANIFOLD_BUILD_BENCHMARKS)
  add_executable(web_viewers ${PROJECT_SOURCE_DIR}/tests/benchmarks/web_viewers.cpp)
  target_link_libraries(web_viewers PRIVATE web_test_support)
  set_target_properties(web_viewers PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/benchmarks)
endif()

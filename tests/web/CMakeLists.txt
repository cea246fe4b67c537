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
target_link_libraries(web_test_support PUBLIC manifold::web)
manifold_test(web_server_test SOURCES server_test.cpp DEPS manifold::web web_test_support)
add_executable(web_fake_station fake_station_main.cpp)
target_link_libraries(web_fake_station PRIVATE web_test_support)
# The page in headless Chromium (skipped, saying why, where Chromium is absent).
manifold_test(web_browser_test SOURCES browser_test.cpp chromium.cpp
              DEPS manifold::web web_test_support ${OpenCV_LIBS})
# What the web view costs: 32 robots, two viewers (a program, not a test).
manifold_benchmark(web_benchmark SOURCES ${PROJECT_SOURCE_DIR}/tests/benchmarks/web_benchmark.cpp
                   DEPS manifold::web web_test_support ${OpenCV_LIBS})

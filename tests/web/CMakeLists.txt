if(NOT TARGET manifold_web)
  return()
endif()
# The pure parts of the web view: JSON, actions, security checks, map images, the page.
manifold_test(web_test
  SOURCES json_test.cpp view_json_test.cpp action_test.cpp auth_test.cpp endpoint_test.cpp
          map_image_test.cpp assets_test.cpp
  DEPS manifold::web ${OpenCV_LIBS})

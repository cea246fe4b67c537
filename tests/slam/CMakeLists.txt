if(NOT TARGET manifold_slam)
  return()
endif()
# One test executable per *_test.cpp in this folder.
file(GLOB slam_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(t ${slam_tests})
  get_filename_component(n ${t} NAME_WE)
  manifold_test(slam_${n} SOURCES ${t} DEPS manifold::slam)
endforeach()

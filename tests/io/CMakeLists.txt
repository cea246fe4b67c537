if(NOT TARGET manifold_io)
  return()
endif()
# One test executable per *_test.cpp in this folder.
file(GLOB io_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(t ${io_tests})
  get_filename_component(n ${t} NAME_WE)
  manifold_test(io_${n} SOURCES ${t} DEPS manifold::io)
endforeach()

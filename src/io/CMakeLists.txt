# io: files in and out. Several people add readers/writers here; every .cpp in this folder is
# part of the library.
file(GLOB io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(io_deps manifold::common manifold::geometry manifold::scan yaml-cpp ZLIB::ZLIB ${OpenCV_LIBS})
foreach(module grid matching graph optimization slam sim mapping exploration)
  if(TARGET manifold_${module})
    list(APPEND io_deps manifold::${module})
  endif()
endforeach()
if(io_sources)
  manifold_module(io SOURCES ${io_sources} DEPS ${io_deps})
endif()

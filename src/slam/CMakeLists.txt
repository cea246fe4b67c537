# slam: the per-robot pipeline of the paper, loop closing / merging, and trajectory evaluation.
# Single-threaded and synchronous. Every .cpp here is part of the library.
file(GLOB slam_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(slam_deps manifold::common manifold::geometry manifold::scan Eigen3::Eigen)
foreach(module grid matching graph optimization)
  if(TARGET manifold_${module})
    list(APPEND slam_deps manifold::${module})
  endif()
endforeach()
if(slam_sources)
  manifold_module(slam SOURCES ${slam_sources} DEPS ${slam_deps})
endif()

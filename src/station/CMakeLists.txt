# station: replay and missions — sessions, SLAM threads, exploration, autosave, status.
# The only module with threads (besides the servers' I/O contexts).
file(GLOB station_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
manifold_module(station SOURCES ${station_sources}
  DEPS manifold::slam manifold::mapping manifold::io manifold::usarsim manifold::graph
       manifold::optimization manifold::exploration manifold::usarsim_client Threads::Threads spdlog::spdlog)

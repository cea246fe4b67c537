# sim/server: the Asio TCP server around the simulator core (Asio stays in this folder).
# It links io (at the server edge) to write truth files atomically; io is added after sim in
# the top-level order, so it is named here and resolved at generate time.
manifold_module(sim_server
  SOURCES connection.cpp host_impl.cpp rate_limited_log.cpp server.cpp truth_recorder.cpp
          wire_encoding.cpp wire_conf.cpp
  DEPS manifold::sim manifold::usarsim manifold::io Boost::headers Threads::Threads spdlog::spdlog)
target_compile_definitions(manifold_sim_server INTERFACE MANIFOLD_HAVE_SIM_SERVER=1)

# sim/server: the Asio TCP server around the simulator core (Asio stays in this folder).
manifold_module(sim_server
  SOURCES connection.cpp host_impl.cpp rate_limited_log.cpp server.cpp wire_encoding.cpp
          wire_conf.cpp
  DEPS manifold::sim manifold::usarsim manifold::common manifold::geometry Boost::headers
       Threads::Threads spdlog::spdlog)

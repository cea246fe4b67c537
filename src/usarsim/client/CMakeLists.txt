# usarsim/client: the Asio TCP client connection to a USARSim server (one per robot). It only
# moves bytes and cuts lines with the codec's framer; decoding is the caller's. Asio stays here.
manifold_module(usarsim_client
  SOURCES connection.cpp connection_options.cpp
  DEPS manifold::usarsim manifold::common Boost::headers Threads::Threads spdlog::spdlog)

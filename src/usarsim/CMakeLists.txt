# The USARSim text protocol as a pure codec (no sockets): framing, line grammar, typed
# messages, wire/world frames, laser conversion. The Asio client lives in client/.
manifold_module(usarsim
  SOURCES framer.cpp segments.cpp numbers.cpp frames.cpp decode.cpp decode_util.cpp
          decode_sen.cpp decode_conf.cpp encode.cpp encode_conf.cpp laser.cpp dialect.cpp
  DEPS manifold::common manifold::geometry manifold::scan)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/client/CMakeLists.txt)
  add_subdirectory(client)
endif()

# sim: the simulator core (world, robots, sensors); pure and step-able. The Asio server that
# speaks USARSim on top of it lives in server/.
manifold_module(sim
  SOURCES world.cpp sim_options.cpp sensor_events.cpp rng.cpp physics.cpp sensors.cpp
          simulation.cpp
  DEPS manifold::common manifold::geometry manifold::scan manifold::usarsim)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/server/CMakeLists.txt)
  add_subdirectory(server)
endif()

# sim: the simulator core (world, robots, sensors, truth); pure and step-able. The Asio server
# that speaks USARSim on top of it lives in server/; truth_files is a leaf over sim and io that
# writes the truth of a run (so neither the core nor the server depends on file formats).
manifold_module(sim
  SOURCES world.cpp sim_options.cpp sensor_events.cpp rng.cpp physics.cpp sensors.cpp
          simulation.cpp
  DEPS manifold::common manifold::geometry manifold::scan manifold::usarsim)
manifold_module(sim_truth SOURCES truth_files.cpp DEPS manifold::sim manifold::io manifold::common)
add_subdirectory(server)

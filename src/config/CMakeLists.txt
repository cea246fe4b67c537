# config: loads and validates every module's options struct from YAML, in one place that knows
# the keys, and writes them back (round trips, shipped files against the defaults).
#   config:     the SLAM and the mission files (what a station reads);
#   sim_config: the simulator's options and its worlds (what the simulator and the scoring read),
#               apart so that the station never links the simulator's world model.
manifold_module(config
  SOURCES yaml_fields.cpp slam_config.cpp mission_config.cpp
  DEPS manifold::common manifold::geometry manifold::grid manifold::slam manifold::exploration
       manifold::io yaml-cpp)
manifold_module(sim_config
  SOURCES sim_config.cpp world_config.cpp
  DEPS manifold::config manifold::common manifold::geometry manifold::sim manifold::io yaml-cpp
       ${OpenCV_LIBS})

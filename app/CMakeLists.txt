# The one executable. Each subcommand lives in its own app/cmd_<name>.cpp and registers
# itself with the registry (command.h); main.cpp only parses and dispatches.
add_executable(manifold
  main.cpp command.cpp progress.cpp mission_cli.cpp
  cmd_demo.cpp cmd_eval.cpp eval_common.cpp eval_relations.cpp eval_poses.cpp eval_map.cpp
  eval_trajectory.cpp eval_landmarks.cpp eval_cleared.cpp cmd_export.cpp cmd_mission.cpp cmd_replay.cpp cmd_sim.cpp cmd_version.cpp)
target_include_directories(manifold PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(manifold PRIVATE
  manifold::common manifold::geometry manifold::io manifold::config manifold::evaluation
  manifold::station manifold::sim manifold::sim_config manifold::sim_truth manifold::sim_server
  manifold::web CLI11::CLI11 spdlog::spdlog)
# CLI11 is header-only and every subcommand's file includes it: parsed once, not 15 times.
target_precompile_headers(manifold PRIVATE <CLI/CLI.hpp> <spdlog/spdlog.h> <filesystem> <string>
                          <vector>)

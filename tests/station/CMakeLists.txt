manifold_test(station_replay_test
  SOURCES replay_test.cpp ${PROJECT_SOURCE_DIR}/tests/matching/synthetic_world.cpp
  DEPS manifold::station)
target_include_directories(station_replay_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/matching)
manifold_test(station_stream_test SOURCES stream_decoder_test.cpp live_map_test.cpp team_mask_test.cpp
  DEPS manifold::station)
if(TARGET manifold_sim_server)
  # Live missions over loopback TCP against the in-process simulator (threads: also run
  # under ThreadSanitizer by scripts/test.sh --sanitize thread).
  manifold_test(station_mission_test SOURCES mission_test.cpp
    DEPS manifold::station manifold::sim_server)
endif()
# The SLAM table on the public logs (scripts/bench.sh runs it; a program, not a test).
manifold_benchmark(slam_log_benchmark
  SOURCES ${PROJECT_SOURCE_DIR}/tests/benchmarks/slam_log_benchmark.cpp
  DEPS manifold::station manifold::io manifold::slam)

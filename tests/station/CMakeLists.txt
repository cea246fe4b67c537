manifold_test(station_replay_test
  SOURCES replay_test.cpp ${PROJECT_SOURCE_DIR}/tests/matching/synthetic_world.cpp
  DEPS manifold::station)
target_include_directories(station_replay_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/matching)

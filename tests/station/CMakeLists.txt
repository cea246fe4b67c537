manifold_test(station_replay_test SOURCES replay_test.cpp
              DEPS manifold::station manifold::test_support)
manifold_test(station_stream_test SOURCES stream_decoder_test.cpp live_map_test.cpp team_mask_test.cpp
              DEPS manifold::station)
# Live missions over loopback TCP against the in-process simulator (threads: also run under
# ThreadSanitizer by scripts/tsan.sh).
manifold_test(station_mission_test SOURCES mission_test.cpp
              DEPS manifold::station manifold::sim_server manifold::sim_truth manifold::sim_config manifold::evaluation
                   manifold::test_support)

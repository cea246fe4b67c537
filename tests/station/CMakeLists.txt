manifold_test(station_replay_test SOURCES replay_test.cpp
              DEPS manifold::station manifold::test_support)
manifold_test(station_stream_test SOURCES stream_decoder_test.cpp live_map_test.cpp team_mask_test.cpp
              recent_poses_test.cpp robot_tracks_test.cpp
              DEPS manifold::station manifold::test_support)
# The mission's units, each on its own with fakes and a manual clock.
manifold_test(station_mission_units_test
  SOURCES startup_test.cpp reconnection_test.cpp tag_drop_test.cpp mission_report_test.cpp
          exploration_control_test.cpp autosaver_test.cpp health_test.cpp
  DEPS manifold::station manifold::test_support)
# Live missions over loopback TCP against the in-process simulator (threads: also run under
# ThreadSanitizer by scripts/tsan.sh).
manifold_test(station_mission_test SOURCES mission_test.cpp
              DEPS manifold::station manifold::sim_server manifold::sim_truth manifold::sim_config
                   manifold::evaluation manifold::test_support)
# The judges' report bundle (GeoTIFFs, jury layer, reports), written by the station.
manifold_test(station_report_test SOURCES report_export_test.cpp graph_report_test.cpp
              DEPS manifold::station manifold::test_support)

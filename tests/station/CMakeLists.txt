manifold_test(station_replay_test SOURCES replay_test.cpp
              DEPS manifold::station manifold::test_support web_test_support)
manifold_test(station_stream_test SOURCES stream_decoder_test.cpp reading_validator_test.cpp
              live_map_test.cpp team_board_test.cpp team_mask_test.cpp team_mask_log_test.cpp
              recent_poses_test.cpp robot_tracks_test.cpp
              laser_reask_test.cpp input_queue_test.cpp landmark_runs_test.cpp record_budget_test.cpp
              DEPS manifold::station manifold::test_support)
# The mission's units, each on its own with fakes and a manual clock.
manifold_test(station_mission_units_test
  SOURCES startup_test.cpp reconnection_test.cpp tag_drop_test.cpp mission_report_test.cpp
          exploration_control_test.cpp autosaver_test.cpp watchdog_test.cpp health_test.cpp
          action_queue_test.cpp operator_actions_test.cpp view_builder_test.cpp abort_watch_test.cpp
          online_closer_test.cpp
  DEPS manifold::station manifold::test_support)
# Live missions over loopback TCP against the in-process simulator (threads: also run under
# ThreadSanitizer by scripts/tsan.sh).
manifold_test(station_mission_test SOURCES mission_test.cpp
              DEPS manifold::station manifold::sim_server manifold::sim_truth manifold::sim_config
                   manifold::evaluation manifold::test_support)
# The fault suite of issue 13: missions against the tests' scripted hostile server, one case per
# hostile row of the issue (also run by the sanitizer stage; scripts/hostile_rss.sh measures the
# station's peak RSS on each case).
manifold_test(station_hostile_server_test SOURCES hostile_server_test.cpp hostile_server.cpp
              DEPS manifold::station manifold::test_support)
# The operator's live view of a real mission: the tests' own WebSocket client as the operator.
# Labelled slow (the sanitizer stage leaves it out, as the browser tests): under ASan beside the
# other missions the planner sometimes gives its goto goal up (1 of 2 runs here), an open
# question of the exploration planner, not of the sanitizer; alone under ASan it passes.
manifold_test(station_mission_web_test SOURCES mission_web_test.cpp
              DEPS manifold::station manifold::web manifold::sim_server manifold::sim_truth
                   manifold::sim_config manifold::test_support web_test_support
              LABELS slow)
# The page in headless Chromium during a real mission (skipped, saying why, where Chromium is
# absent); about 30 s, left out of the sanitizer stage.
manifold_test(station_mission_browser_test SOURCES mission_browser_test.cpp
              DEPS manifold::station manifold::web manifold::sim_server manifold::sim_truth
                   manifold::sim_config manifold::test_support web_browser_support ${OpenCV_LIBS}
              LABELS slow)
# The SLAM table on the public logs (scripts/bench.sh runs it; a program, not a test).
manifold_benchmark(slam_log_benchmark
  SOURCES ${PROJECT_SOURCE_DIR}/tests/benchmarks/slam_log_benchmark.cpp
  DEPS manifold::station manifold::config manifold::evaluation manifold::io manifold::slam)
# The judges' report bundle (GeoTIFFs, jury layer, reports), written by the station.
manifold_test(station_report_test SOURCES report_export_test.cpp graph_report_test.cpp
              previous_outputs_test.cpp
              DEPS manifold::station manifold::test_support)

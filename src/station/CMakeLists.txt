# station: replay and missions: sessions, SLAM threads, exploration, autosave, status, the
# operator's live view (the web server's views and actions), the judges' report export. The only
# module with threads (besides the servers' I/O contexts). It never sees the truth (evaluation).
manifold_module(station
  SOURCES action_queue.cpp autosaver.cpp exploration_control.cpp exploration_debug.cpp
          graph_report.cpp health.cpp live_map.cpp mission.cpp mission_clock.cpp
          mission_report.cpp mission_web.cpp operator_actions.cpp operator_view.cpp outputs.cpp
          previous_outputs.cpp abort_watch.cpp input_queue.cpp laser_reask.cpp record_budget.cpp
          reading_validator.cpp reconnection.cpp recent_poses.cpp replay.cpp replay_view.cpp
          landmark_runs.cpp online_closer.cpp report_export.cpp robot_tracks.cpp robot_session.cpp scan_source.cpp
          session_recorder.cpp sim_clock.cpp startup.cpp stream_decoder.cpp tag_drop.cpp
          team_board.cpp team_mask.cpp team_mask_log.cpp view_builder.cpp watchdog.cpp
  DEPS manifold::common manifold::geometry manifold::scan manifold::grid manifold::graph
       manifold::optimization manifold::slam manifold::mapping manifold::exploration
       manifold::usarsim manifold::usarsim_client manifold::io manifold::config manifold::web
       Threads::Threads spdlog::spdlog)

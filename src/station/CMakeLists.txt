# station: replay and missions: sessions, SLAM threads, exploration, autosave, status, the
# judges' report export. The only
# module with threads (besides the servers' I/O contexts). It never sees the truth (evaluation).
manifold_module(station
  SOURCES autosaver.cpp exploration_control.cpp exploration_debug.cpp graph_report.cpp health.cpp
          live_map.cpp mission.cpp mission_clock.cpp mission_report.cpp outputs.cpp
          reconnection.cpp recent_poses.cpp replay.cpp report_export.cpp
          robot_tracks.cpp robot_session.cpp scan_source.cpp session_recorder.cpp startup.cpp
          stream_decoder.cpp tag_drop.cpp team_mask.cpp
  DEPS manifold::common manifold::geometry manifold::scan manifold::grid manifold::graph
       manifold::optimization manifold::slam manifold::mapping manifold::exploration
       manifold::usarsim manifold::usarsim_client manifold::io manifold::config
       Threads::Threads spdlog::spdlog)

#include "station/mission_report.h"

#include <gtest/gtest.h>

#include "graph/graph.h"

namespace manifold::station {
namespace {

RobotReport Robot(const std::string& name, double distance_m, std::size_t nodes) {
  RobotReport r{name, "going to frontier 2", {}};
  r.status.connection = usarsim::client::ConnectionState::kConnected;
  r.status.mapping.distance_m = distance_m;
  r.status.mapping.slam.nodes = nodes;
  r.status.scans_processed = 40;
  r.status.last_scan_receive_s = 9.5;
  r.status.last_lag_s = 0.01;
  r.status.max_lag_s = 0.25;
  return r;
}

MissionProgress Progress() {
  MissionProgress p;
  p.server = "127.0.0.1:3000";
  p.sim_elapsed_s = 42.04;
  p.wall_elapsed_s = 8.5;
  p.session_clock_s = 10.0;
  p.frontiers = 3;
  p.free_area_m2 = 123.4;
  p.max_lag_s = 0.25;
  return p;
}

TEST(MissionReport, StatusLinesSayTheMissionAndEveryRobot) {
  RobotReport bad = Robot("Robot2", 1.0, 2);
  bad.status.scans_dropped = 4;
  bad.status.late_scans = 2;
  bad.status.last_scan_receive_s = -1.0;
  const auto lines = StatusLines(Progress(), 17, {Robot("Robot1", 12.34, 15), bad});
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "t=42.0 s sim, 8.5 s wall; nodes 17, map 123 m² free, 3 frontiers");
  EXPECT_NE(lines[1].find("Robot1: connected, going to frontier 2; nodes 15, 12.3 m, queue 0"),
            std::string::npos) << lines[1];
  EXPECT_NE(lines[1].find("last scan 0.5 s ago"), std::string::npos) << lines[1];
  EXPECT_NE(lines[2].find("last scan never, 4 scans dropped, FALLING BEHIND (2 late)"),
            std::string::npos) << lines[2];
}

TEST(MissionReport, TheStatusShowsTheQueuesBytesAndDropsOverItsByteBound) {
  RobotReport r = Robot("Robot1", 1.0, 2);
  r.status.queue_depth = 12;
  r.status.queue_bytes = 400 * 1024;
  r.status.scans_dropped = 9;
  r.status.scans_dropped_for_bytes = 7;
  const auto lines = StatusLines(Progress(), 2, {r});
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NE(lines[1].find("queue 12 (400 KiB)"), std::string::npos) << lines[1];
  EXPECT_NE(lines[1].find("9 scans dropped (7 over the queue's byte bound)"), std::string::npos)
      << lines[1];
}

TEST(MissionReport, SummaryYamlHoldsTheGraphAndEveryRobot) {
  graph::Graph g;
  ASSERT_TRUE(g.AddNode({RobotId{0}, 1.0, {}, nullptr, std::nullopt}).ok());
  const std::string yaml =
      SummaryYaml("duration", Progress(), *g.Snapshot(), {Robot("Robot1", 12.34, 15)});
  EXPECT_NE(yaml.find("stop_reason: \"duration\"\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("server: \"127.0.0.1:3000\"\n"), std::string::npos);
  EXPECT_NE(yaml.find("nodes: 1\n"), std::string::npos);
  EXPECT_NE(yaml.find("sim_duration_s: 42.040\n"), std::string::npos);
  EXPECT_NE(yaml.find("per_robot:\n  Robot1: {distance_m: 12.34, scans: 40,"), std::string::npos);
  EXPECT_NE(yaml.find("dialect: unknown}\n"), std::string::npos) << "no line told it";
  slam::LoopClosureReport loops;
  loops.links = 3;
  loops.proximity_links = 5;
  EXPECT_NE(LoopClosureYaml(loops, 1).find("loop_closure_links: 3\n"), std::string::npos);
}

TEST(MissionReport, TheSummaryCountsLoopLinksOfBothKinds) {
  graph::Graph g;
  slam::LoopClosureReport loops;
  loops.links = 3;
  loops.proximity_links = 5;
  const MissionSummary s =
      MakeMissionSummary("stop requested", Progress(), *g.Snapshot(), loops, 4,
                         {Robot("Robot1", 12.34, 15)});
  EXPECT_EQ(s.loop_links, 8u);
  EXPECT_EQ(s.autosaves, 4u);
  EXPECT_EQ(s.components_after_loop_closing, 0u);  // no components, none after
  ASSERT_EQ(s.robots.size(), 1u);
  EXPECT_EQ(s.robots[0].nodes, 15u);
  EXPECT_EQ(s.robots[0].final_state, "going to frontier 2");
}

}  // namespace
}  // namespace manifold::station

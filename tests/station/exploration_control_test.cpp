#include "station/exploration_control.h"

#include <gtest/gtest.h>

#include <memory>

#include "graph/graph.h"
#include "support/synthetic_world.h"

namespace manifold::station {
namespace {

using geometry::SE2;

// A robot in a 10 x 6 m room with a door on the east wall, one node mapped from where it stands.
struct Room {
  manifold::testing::World world;
  graph::Graph graph;
  std::shared_ptr<const scan::LaserScan> scan;
  Room() {
    world.segments = {{{0, 0}, {10, 0}}, {{10, 0}, {10, 2.5}}, {{10, 3.5}, {10, 6}},
                      {{10, 6}, {0, 6}}, {{0, 6}, {0, 0}}};
    manifold::testing::LaserSpec spec;
    spec.range_sigma_m = 0.0;
    spec.range_max_m = 20.0;
    scan = std::make_shared<scan::LaserScan>(
        manifold::testing::Cast(world, SE2(2.0, 3.0, 0.0), spec, 1));
    EXPECT_TRUE(graph.AddNode({RobotId{0}, 0.0, SE2(2.0, 3.0, 0.0), scan, std::nullopt}).ok());
  }
};

TEST(ExplorationControl, OnlyRobotsWithALiveScanGetACommandAndTheMapIsUpToDate) {
  Room room;
  ExplorationControl control(2, exploration::ExplorerOptions{}, grid::GridOptions{});
  const std::vector<ExploringRobot> team = {
      {RobotId{0}, SE2(2.0, 3.0, 0.0), SE2(2.0, 3.0, 0.0), room.scan.get()},
      {RobotId{1}, std::nullopt, SE2(4.0, 3.0, 0.0), nullptr}};  // not connected yet
  const auto commands = control.Step(*room.graph.Snapshot(), team, 1.0);
  ASSERT_EQ(commands.size(), 1u);
  EXPECT_EQ(commands[0].robot, 0u);
  EXPECT_FALSE(commands[0].command.state.empty());
  // The room's floor (about 59 m² inside the walls, less what the robot cannot see) is free.
  const double free = FreeAreaM2(control.live_map().grid());
  EXPECT_GT(free, 40.0);
  EXPECT_LT(free, 62.0);
  EXPECT_EQ(control.live_map().nodes_inserted(), 1u);
  EXPECT_GE(control.planner_time_s(), 0.0);
}

TEST(ExplorationControl, FreeAreaCountsFreeCellsOnly) {
  grid::GridOptions o;
  o.resolution_m = 0.5;
  grid::OccupancyGrid g(o, {0.0, 0.0}, 4, 4);
  for (int x = 0; x < 4; ++x) g.SetLogOdds({x, 0}, o.clamp_min);  // 4 free cells of 0.25 m²
  g.SetLogOdds({0, 1}, o.clamp_max);
  EXPECT_NEAR(FreeAreaM2(g), 1.0, 1e-12);
}

}  // namespace
}  // namespace manifold::station

// The operator's view of a mission as the builder makes it: each robot's state from the
// planner's words, trails (spaced, thinned, a new one for a new session), components and the
// robots in them, landmarks with their labels, closures between their nodes, frontiers, and the
// map image made again only when the live map changed and its period has passed.
#include "station/view_builder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "graph/graph.h"

namespace manifold::station {
namespace {

using geometry::SE2;
using web::RobotState;

std::shared_ptr<const scan::LaserScan> Ring(double range) {
  auto s = std::make_shared<scan::LaserScan>();
  s->angle_min_rad = -M_PI;
  s->angle_increment_rad = M_PI / 90;
  s->range_min_m = 0.1;
  s->range_max_m = 10.0;
  s->ranges_m.assign(180, static_cast<float>(range));
  return s;
}

RobotFrame Frame(const std::string& name, std::uint32_t id, std::string state,
                 std::optional<SE2> pose = std::nullopt) {
  RobotFrame f;
  f.view.name = name;
  f.view.world_T_robot = pose;
  f.id = RobotId{id};
  f.planner_state = std::move(state);
  f.session = 1;
  return f;
}

TEST(ViewBuilder, RobotStatesFromThePlannersWords) {
  struct Case {
    const char* words;
    RobotState state;
    const char* detail;
  } cases[] = {
      {"", RobotState::kStarting, ""},
      {"starting", RobotState::kStarting, "starting"},
      {"waiting for map", RobotState::kStarting, "waiting for map"},
      {"exploring", RobotState::kExploring, ""},
      {"scanning", RobotState::kExploring, "scanning"},
      {"no path", RobotState::kExploring, "no path"},
      {"going to frontier 3", RobotState::kGoingToFrontier, "frontier 3"},
      {"going to operator goal", RobotState::kGoingToGoal, ""},
      {"recovering", RobotState::kRecovering, ""},
      {"paused", RobotState::kPaused, ""},
      {"done", RobotState::kDone, ""},
  };
  for (const auto& c : cases) {
    std::string detail = "stale";
    EXPECT_EQ(RobotStateOf(Frame("R", 0, c.words), &detail), c.state) << c.words;
    EXPECT_EQ(detail, c.detail) << c.words;
  }
  std::string detail;
  RobotFrame lost = Frame("R", 0, "going to frontier 1");
  lost.lost = true;
  EXPECT_EQ(RobotStateOf(lost, &detail), RobotState::kLost);
  EXPECT_EQ(detail, "reconnecting");
  lost.gone = true;
  EXPECT_EQ(RobotStateOf(lost, &detail), RobotState::kDisconnected);
  RobotFrame noted = Frame("R", 0, "scanning");
  noted.note = "operator goal unreachable";
  EXPECT_EQ(RobotStateOf(noted, &detail), RobotState::kExploring);
  EXPECT_EQ(detail, "scanning; operator goal unreachable");
}

TEST(ViewBuilder, TrailsAreSpacedThinnedAndStartAgainWithANewSession) {
  ViewBuilder builder({.map_period_s = 1.0, .trail_spacing_m = 0.095, .max_trail_points = 50});
  for (int k = 0; k <= 100; ++k) builder.Track(0, SE2(0.02 * k, 0.0, 0.0), 1);  // 2 m
  ViewFrame frame;
  frame.robots = {Frame("Alpha", 0, "exploring", SE2(2.0, 0.0, 0.0))};
  web::View view = builder.Build(frame, 0.0);
  ASSERT_EQ(view.robots.size(), 1u);
  const auto& trail = view.robots[0].trail_world;
  ASSERT_EQ(trail.size(), 21u);  // one point every 0.1 m (every fifth pose)
  EXPECT_NEAR(trail.front().x, 0.0, 1e-9);
  EXPECT_NEAR(trail.back().x, 2.0, 1e-9);
  for (std::size_t i = 1; i < trail.size(); ++i) {
    EXPECT_GE((trail[i] - trail[i - 1]).Norm(), 0.095);
  }
  // 10 m more: thinned to at most 50 points, the newest kept, still in order.
  for (int k = 0; k <= 500; ++k) builder.Track(0, SE2(2.0 + 0.02 * k, 0.0, 0.0), 1);
  frame.robots[0].view.world_T_robot = SE2(12.0, 0.0, 0.0);
  view = builder.Build(frame, 0.5);
  const auto& long_trail = view.robots[0].trail_world;
  EXPECT_LE(long_trail.size(), 50u);
  EXPECT_GE(long_trail.size(), 20u);
  EXPECT_NEAR(long_trail.back().x, 12.0, 1e-9);
  EXPECT_LT(long_trail.front().x, 1.0);
  for (std::size_t i = 1; i < long_trail.size(); ++i)
    EXPECT_GT(long_trail[i].x, long_trail[i - 1].x);
  // A respawn (session 2) at the start: a new trail, not a line back across the map.
  frame.robots[0].session = 2;
  frame.robots[0].view.world_T_robot = SE2(0.0, 1.0, 0.0);
  view = builder.Build(frame, 1.0);
  ASSERT_EQ(view.robots[0].trail_world.size(), 1u);
  EXPECT_NEAR(view.robots[0].trail_world[0].y, 1.0, 1e-9);
}

TEST(ViewBuilder, ComponentsLandmarksClosuresFrontiersAndTheMap) {
  graph::Graph graph;
  // Alpha: two nodes in one component; Bravo: one node, then a lost track's node (a new one).
  auto a0 = graph.AddNode({RobotId{0}, 0.0, SE2(0.0, 0.0, 0.0), Ring(2.0), std::nullopt});
  ASSERT_TRUE(a0.ok());
  auto a1 = graph.AddLinkedNode({RobotId{0}, 1.0, SE2(1.0, 0.0, 0.0), Ring(2.0), std::nullopt}, *a0,
                                SE2(1.0, 0.0, 0.0), Eigen::Matrix3d::Identity() * 0.01);
  ASSERT_TRUE(a1.ok());
  auto b0 = graph.AddNode({RobotId{1}, 0.0, SE2(5.0, 0.0, 0.0), Ring(2.0), std::nullopt});
  auto b1 = graph.AddNode({RobotId{1}, 2.0, SE2(5.0, 3.0, 0.0), Ring(2.0), std::nullopt});
  ASSERT_TRUE(b0.ok() && b1.ok());
  ASSERT_TRUE(
      graph.AddObservation({{LandmarkType::kRfid, 7}, *a1, {0.5, 0.5}, std::nullopt, 1.0, ""})
          .ok());
  ASSERT_TRUE(
      graph
          .AddObservation(
              {{LandmarkType::kVictim, 2}, *b0, {1.0, 0.0}, std::nullopt, 0.0, "victim2 injured"})
          .ok());
  const auto data = graph.Snapshot();

  LiveMap map(grid::GridOptions{});
  map.Update(*data);
  ViewBuilder builder;
  ViewFrame frame;
  frame.title = "testroom";
  frame.clock_s = 12.0;
  frame.time_left_s = 48.0;
  frame.robots = {Frame("Alpha", 0, "going to frontier 0", SE2(1.0, 0.0, 0.0)),
                  Frame("Bravo", 1, "paused", SE2(5.0, 3.0, 0.0))};
  frame.graph = data.get();
  frame.map = &map;
  std::vector<exploration::Frontier> frontiers(1);
  frontiers[0].goal_world = {3.0, 1.0};
  frontiers[0].size_m = 1.5;
  frame.frontiers = &frontiers;
  // A closure the autosave's loop closing accepted on its copy, between Alpha's and Bravo's.
  frame.closures = {
      {*a1, *b0, SE2(4.0, 0.0, 0.0), Eigen::Matrix3d::Identity(), graph::LinkKind::kLoopClosure}};
  const web::View view = builder.Build(frame, 10.0);

  EXPECT_EQ(view.title, "testroom");
  EXPECT_EQ(view.mode, "mission");
  EXPECT_NEAR(view.clock_s, 12.0, 1e-12);
  EXPECT_NEAR(view.time_left_s, 48.0, 1e-12);
  ASSERT_EQ(view.robots.size(), 2u);
  EXPECT_EQ(view.robots[0].state, RobotState::kGoingToFrontier);
  EXPECT_EQ(view.robots[1].state, RobotState::kPaused);
  ASSERT_EQ(view.components.size(), 3u);
  ASSERT_GE(view.robots[0].component, 0);
  ASSERT_GE(view.robots[1].component, 0);
  EXPECT_EQ(view.components[view.robots[0].component].robots, std::vector<std::string>{"Alpha"});
  EXPECT_EQ(view.components[view.robots[0].component].nodes, 2u);
  EXPECT_EQ(view.components[view.robots[1].component].robots, std::vector<std::string>{"Bravo"});
  EXPECT_NE(view.robots[0].component, view.robots[1].component);
  ASSERT_EQ(view.landmarks.size(), 2u);
  EXPECT_EQ(view.landmarks[0].label, "7");  // the tag: its id
  EXPECT_NEAR(view.landmarks[0].world_p.x, 1.5, 1e-9);
  EXPECT_NEAR(view.landmarks[0].world_p.y, 0.5, 1e-9);
  EXPECT_EQ(view.landmarks[1].label, "victim2");  // the victim: its name
  EXPECT_NEAR(view.landmarks[1].world_p.x, 6.0, 1e-9);
  ASSERT_EQ(view.closures.size(), 1u);  // the odometry link is no closure
  EXPECT_NEAR(view.closures[0].from_world.x, 1.0, 1e-9);
  EXPECT_NEAR(view.closures[0].to_world.x, 5.0, 1e-9);
  EXPECT_EQ(view.closures[0].kind, "loop-closure");
  ASSERT_EQ(view.frontiers.size(), 1u);
  EXPECT_NEAR(view.frontiers[0].size_m, 1.5, 1e-12);
  ASSERT_TRUE(view.map);
  EXPECT_FALSE(view.map->empty());
  // Cut to the known cells (rings of 2 m around x 0..5, y 0..3) and 1 m around them.
  const web::MapImage& m = *view.map;
  EXPECT_NEAR(m.origin_world.x, -3.0, 0.15);
  EXPECT_NEAR(m.origin_world.y, -3.0, 0.15);
  EXPECT_NEAR(m.origin_world.x + m.width * m.resolution_m, 8.0, 0.15);
  EXPECT_NEAR(m.origin_world.y + m.height * m.resolution_m, 6.0, 0.15);
  EXPECT_LE(m.width, map.grid().width());
  EXPECT_EQ(view.map->revision, 1u);

  // Unchanged map: the same image is shared, no new one made.
  const web::View again = builder.Build(frame, 12.0);
  EXPECT_EQ(again.map.get(), view.map.get());
  // Changed (a new node), but within the period: still the old one; after it, a new revision.
  ASSERT_TRUE(graph.AddNode({RobotId{0}, 3.0, SE2(0.0, 12.0, 0.0), Ring(2.0), std::nullopt}).ok());
  map.Update(*graph.Snapshot());
  EXPECT_EQ(builder.Build(frame, 10.5).map.get(), view.map.get());
  const web::View later = builder.Build(frame, 11.1);
  ASSERT_TRUE(later.map);
  EXPECT_EQ(later.map->revision, 2u);
  EXPECT_GT(later.map->height, view.map->height);
  EXPECT_EQ(builder.maps_made(), 2u);
}

}  // namespace
}  // namespace manifold::station

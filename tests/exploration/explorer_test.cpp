#include "exploration/explorer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "grid/ray_insertion.h"
#include "test_world.h"

namespace manifold::exploration {
namespace {

using geometry::Point2;
using geometry::SE2;
using testing::World;

using testing::TwoRooms;

// Free space a robot can reach or see: inside the rooms, off the walls and outside the crate.
bool ReachableFree(const World& w, Point2 p) {
  const bool inside = p.x > 0.0 && p.x < 8.0 && p.y > 0.0 && p.y < 4.0;
  const bool in_crate = p.x > 5.8 && p.x < 6.6 && p.y > 0.8 && p.y < 1.6;
  return inside && !in_crate && w.Clearance(p) > 0.1;
}

// Four 4 x 4 m rooms in a 2 x 2 block, doors between neighbours (three of the four walls).
World FourRooms() {
  World w;
  w.AddBox(0.0, 0.0, 8.0, 8.0);
  w.segments.push_back({{4.0, 0.0}, {4.0, 1.4}});  // lower middle wall, door 1.4..2.6
  w.segments.push_back({{4.0, 2.6}, {4.0, 5.4}});  // no door between the upper rooms' ...
  w.segments.push_back({{4.0, 6.6}, {4.0, 8.0}});  // ... but one at 5.4..6.6
  w.segments.push_back({{0.0, 4.0}, {1.4, 4.0}});  // left horizontal wall, door 1.4..2.6
  w.segments.push_back({{2.6, 4.0}, {8.0, 4.0}});  // right: closed
  return w;
}

struct MissionResult {
  bool done = false;
  double time_s = 0.0;
  double min_clearance_m = 1e9;
  int collisions = 0;
  double known_fraction = 0.0;
  std::vector<double> max_x_m;
  std::vector<std::string> states;  // robot 0's state changes
};

// Runs the team (10 Hz control, scans into the map at 5 Hz) until done or max_time_s.
MissionResult RunMission(const World& world, std::vector<SE2> poses, geometry::Point2 map_max,
                         double max_time_s, bool (*reachable_free)(const World&, Point2)) {
  grid::GridOptions grid_options;
  grid_options.max_range_m = 8.0;
  auto map = grid::OccupancyGrid::FromBounds({{-1.0, -1.0}, map_max}, grid_options);
  ExplorerOptions options;
  ExplorationPlanner planner(poses.size(), options);
  MissionResult result;
  result.max_x_m.assign(poses.size(), -1e9);
  const double dt = 0.1;
  for (int step = 0; step * dt < max_time_s; ++step) {
    const double t = step * dt;
    std::vector<scan::LaserScan> scans;
    std::vector<const scan::LaserScan*> scan_ptrs;
    for (const SE2& pose : poses) scans.push_back(testing::SimulateScan(world, pose));
    for (std::size_t r = 0; r < poses.size(); ++r) {
      if (step % 2 == 0) {
        EXPECT_TRUE(grid::InsertScan(map, scans[r], poses[r]).ok());
      }
      scan_ptrs.push_back(&scans[r]);
    }
    const auto commands = planner.Update(map, poses, scan_ptrs, t);
    if (result.states.empty() || result.states.back() != commands[0].state) {
      result.states.push_back(commands[0].state);
    }
    if (planner.done()) {
      result.done = true;
      result.time_s = t;
      break;
    }
    for (std::size_t r = 0; r < poses.size(); ++r) {
      const SE2 next = testing::Drive(poses[r], commands[r].wheels, dt, options.controller);
      if (world.Clearance(next.translation()) < options.controller.robot_radius_m) {
        ++result.collisions;  // the wall stops the robot
      } else {
        poses[r] = next;
      }
      result.min_clearance_m =
          std::min(result.min_clearance_m, world.Clearance(poses[r].translation()));
      result.max_x_m[r] = std::max(result.max_x_m[r], poses[r].x());
    }
  }
  int reachable = 0, known = 0;
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (!reachable_free(world, map.CellCenter({x, y}))) continue;
      ++reachable;
      known += map.State({x, y}) != grid::CellState::kUnknown ? 1 : 0;
    }
  }
  result.known_fraction = static_cast<double>(known) / reachable;
  return result;
}

std::string Trace(const MissionResult& r) {
  std::string trace;
  for (const auto& s : r.states) trace += s + " | ";
  return trace;
}

TEST(ExplorerTest, OneRobotExploresTwoRoomsUntilDone) {
  const World world = TwoRooms();
  const MissionResult r = RunMission(world, {SE2(1.0, 1.0, 0.3)}, {9.0, 5.0}, 240.0, ReachableFree);
  EXPECT_TRUE(r.done) << Trace(r);
  EXPECT_GE(r.known_fraction, 0.9) << Trace(r);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GE(r.min_clearance_m, 0.3);  // the disc never touches a wall
  EXPECT_GT(r.max_x_m[0], 4.5);       // went through the door
  std::printf("two rooms: %.1f s, known %.3f, min clearance %.3f m, collisions %d\n%s\n", r.time_s,
              r.known_fraction, r.min_clearance_m, r.collisions, Trace(r).c_str());
}

TEST(ExplorerTest, RobotStartingFacingAWallStillExplores) {
  const World world = TwoRooms();
  // 0.45 m from the left wall, facing it.
  const MissionResult r =
      RunMission(world, {SE2(0.45, 2.0, 3.0)}, {9.0, 5.0}, 240.0, ReachableFree);
  EXPECT_TRUE(r.done) << Trace(r);
  EXPECT_GE(r.known_fraction, 0.9);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GE(r.min_clearance_m, 0.14);
  std::printf("facing a wall: %.1f s, known %.3f, min clearance %.3f m\n", r.time_s,
              r.known_fraction, r.min_clearance_m);
}

bool InsideFourRooms(const World& w, Point2 p) {
  return p.x > 0.0 && p.x < 8.0 && p.y > 0.0 && p.y < 8.0 && w.Clearance(p) > 0.1;
}

TEST(ExplorerTest, TwoRobotsExploreFourRoomsTogether) {
  const World world = FourRooms();
  const MissionResult r = RunMission(world, {SE2(1.0, 1.0, 0.0), SE2(1.0, 2.0, 0.0)}, {9.0, 9.0},
                                     300.0, InsideFourRooms);
  EXPECT_TRUE(r.done) << Trace(r);
  EXPECT_GE(r.known_fraction, 0.9);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GE(r.min_clearance_m, 0.3);
  std::printf("four rooms, two robots: %.1f s, known %.3f, min clearance %.3f m\n", r.time_s,
              r.known_fraction, r.min_clearance_m);
}

TEST(ExplorerTest, EmptyMapWaitsAndAKnownClosedRoomIsDone) {
  ExplorationPlanner planner(2);
  const grid::OccupancyGrid empty;
  const auto wait = planner.Update(empty, {SE2(), SE2()}, {nullptr, nullptr}, 0.0);
  ASSERT_EQ(wait.size(), 2u);
  EXPECT_EQ(wait[0].state, "waiting for map");
  EXPECT_FALSE(planner.done());
  // A fully known closed room: nothing to explore.
  const auto room = testing::MakeGrid({-1.0, -1.0}, 6.0, 6.0, [](Point2 p) {
    const bool inside = p.x > 0.0 && p.x < 4.0 && p.y > 0.0 && p.y < 4.0;
    return inside ? grid::CellState::kFree : grid::CellState::kOccupied;
  });
  const auto done = planner.Update(room, {SE2(1, 1, 0), SE2(3, 3, 0)}, {nullptr, nullptr}, 0.1);
  EXPECT_TRUE(planner.done());
  EXPECT_EQ(done[1].state, "done");
  EXPECT_NEAR(done[0].wheels.left_radps, 0.0, 1e-12);
}

TEST(ExplorerTest, TwoRobotsTakeDifferentFrontiers) {
  // A known corridor open at both ends; the robots stand in the middle.
  const auto map = testing::MakeGrid({-1.0, -1.0}, 12.0, 4.0, [](Point2 p) {
    if (p.y < 0.0 || p.y > 2.0) return grid::CellState::kOccupied;
    return p.x > 0.0 && p.x < 10.0 ? grid::CellState::kFree : grid::CellState::kUnknown;
  });
  ExplorationPlanner planner(2);
  const auto c = planner.Update(map, {SE2(4.5, 1.0, 0), SE2(5.5, 1.0, 0)}, {nullptr, nullptr}, 0.0);
  ASSERT_EQ(planner.frontiers().size(), 2u);
  ASSERT_GE(c[0].frontier, 0);
  ASSERT_GE(c[1].frontier, 0);
  EXPECT_NE(c[0].frontier, c[1].frontier);
  ASSERT_TRUE(c[0].goal_world && c[1].goal_world);
  EXPECT_LT(c[0].goal_world->x, 1.0);  // the left robot goes left
  EXPECT_GT(c[1].goal_world->x, 9.0);
  EXPECT_EQ(c[0].state, "going to frontier " + std::to_string(c[0].frontier));
}

// A robot that cannot move (something the map does not show holds it) gets stuck on the way
// to the nearer end of a corridor; after max_recoveries_per_goal recoveries it gives that
// goal up and heads for the other end.
TEST(ExplorerTest, AGoalTheRobotKeepsGettingStuckOnIsGivenUp) {
  const auto map = testing::MakeGrid({-1.0, -1.0}, 12.0, 4.0, [](Point2 p) {
    if (p.y < 0.0 || p.y > 2.0) return grid::CellState::kOccupied;
    return p.x > 0.0 && p.x < 10.0 ? grid::CellState::kFree : grid::CellState::kUnknown;
  });
  ExplorerOptions options;
  ExplorationPlanner planner(1, options);
  const SE2 held(3.5, 1.0, 3.14159);  // facing the left end, 3.5 m away; the right end is 6.5 m
  std::vector<std::string> states;
  std::optional<Point2> first_goal, last_goal;
  for (int step = 0; step < 600; ++step) {
    const auto c = planner.Update(map, {held}, {nullptr}, 0.1 * step);
    if (states.empty() || states.back() != c[0].state) states.push_back(c[0].state);
    if (c[0].goal_world) {
      if (!first_goal) first_goal = c[0].goal_world;
      last_goal = c[0].goal_world;
    }
  }
  std::string trace;
  for (const auto& s : states) trace += s + " | ";
  ASSERT_TRUE(first_goal && last_goal) << trace;
  EXPECT_LT(first_goal->x, 1.0) << trace;  // the nearer end first
  EXPECT_GT(last_goal->x, 9.0) << trace;   // given up after the recoveries: the other end
  EXPECT_GE(std::count(states.begin(), states.end(), "recovering"), options.max_recoveries_per_goal)
      << trace;
}

}  // namespace
}  // namespace manifold::exploration

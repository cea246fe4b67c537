// The operator's say over the exploration (issue 16): a held robot stands still while its
// teammate explores on, a robot sent to a point drives there through a door and then explores
// on its own again, and a point it cannot reach is given up at once, saying so. Simulated with
// the tests' skid-steer model in a known map of two rooms.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "exploration/explorer.h"
#include "grid/ray_insertion.h"
#include "test_world.h"

namespace manifold::exploration {
namespace {

using geometry::Point2;
using geometry::SE2;
using testing::World;

using testing::TwoRooms;

bool InCrate(Point2 p) { return p.x > 5.8 && p.x < 6.6 && p.y > 0.8 && p.y < 1.6; }

// The map as if fully explored: walls and the crate occupied, the rest of the rooms free;
// or only the left room known (the door is the one frontier).
grid::OccupancyGrid KnownMap(const World& w, bool right_room_known) {
  return testing::MakeGrid({-1.0, -1.0}, 10.0, 6.0, [&](Point2 p) {
    const bool inside = p.x > 0.0 && p.x < 8.0 && p.y > 0.0 && p.y < 4.0;
    if (!inside || w.Clearance(p) < 0.05 || InCrate(p)) {
      return inside || right_room_known || p.x < 4.0 ? grid::CellState::kOccupied
                                                     : grid::CellState::kUnknown;
    }
    return right_room_known || p.x < 4.0 ? grid::CellState::kFree : grid::CellState::kUnknown;
  });
}

// The team in the map: one planner update and one drive step of dt per Step().
struct Team {
  Team(const World& w, std::vector<SE2> start, grid::OccupancyGrid m)
      : world(w), map(std::move(m)), planner(start.size()), poses(std::move(start)) {}

  std::vector<RobotCommand> Step() {
    std::vector<scan::LaserScan> scans;
    std::vector<const scan::LaserScan*> pointers;
    for (const SE2& p : poses) scans.push_back(testing::SimulateScan(world, p));
    for (std::size_t r = 0; r < poses.size(); ++r) {
      if (mapping && step % 2 == 0) {  // 5 Hz
        EXPECT_TRUE(grid::InsertScan(map, scans[r], poses[r]).ok()) << "the room fits the grid";
      }
      pointers.push_back(&scans[r]);
    }
    ++step;
    auto commands = planner.Update(map, poses, pointers, t);
    for (std::size_t r = 0; r < poses.size(); ++r) {
      const SE2 next = testing::Drive(poses[r], commands[r].wheels, dt);
      if (world.Clearance(next.translation()) < 0.3) {
        ++collisions;
      } else {
        poses[r] = next;
      }
    }
    t += dt;
    return commands;
  }

  const World& world;
  grid::OccupancyGrid map;
  ExplorationPlanner planner;
  std::vector<SE2> poses;
  double t = 0.0;
  double dt = 0.1;
  bool mapping = false;  // the robots' scans go into the map
  int step = 0;
  int collisions = 0;
};

TEST(ExplorerOperatorTest, AHeldRobotStandsStillWhileItsTeammateExploresOn) {
  const World world = TwoRooms();
  grid::GridOptions grid_options;
  grid_options.max_range_m = 8.0;
  Team team(world, {SE2(1.0, 1.0, 0.0), SE2(1.0, 3.0, 0.0)},
            grid::OccupancyGrid::FromBounds({{-1.0, -1.0}, {9.0, 5.0}}, grid_options));
  team.mapping = true;
  for (int k = 0; k < 20; ++k) team.Step();
  team.planner.SetHeld(0, true);
  EXPECT_TRUE(team.planner.held(0));
  const SE2 held_at = team.poses[0];
  const SE2 mate_at = team.poses[1];
  for (int k = 0; k < 150; ++k) {
    const auto c = team.Step();
    ASSERT_EQ(c[0].state, "paused") << k;
    EXPECT_NEAR(c[0].wheels.left_radps, 0.0, 1e-12);
    EXPECT_NEAR(c[0].wheels.right_radps, 0.0, 1e-12);
    EXPECT_FALSE(c[0].goal_world.has_value());
    EXPECT_NE(c[1].state, "paused");
  }
  EXPECT_LT((team.poses[0].translation() - held_at.translation()).Norm(), 1e-9);
  // The teammate explored on alone.
  EXPECT_GT((team.poses[1].translation() - mate_at.translation()).Norm(), 1.5);

  team.planner.SetHeld(0, false);
  double moved = 0.0;
  SE2 last = team.poses[0];
  for (int k = 0; k < 100; ++k) {
    const auto c = team.Step();
    EXPECT_NE(c[0].state, "paused");
    moved += (team.poses[0].translation() - last.translation()).Norm();
    last = team.poses[0];
  }
  EXPECT_GT(moved, 0.5) << "released, it plans and drives again: " << team.Step()[0].state;
  EXPECT_EQ(team.collisions, 0);
}

TEST(ExplorerOperatorTest, ARobotSentToAPointDrivesThereThenExploresOnItsOwn) {
  const World world = TwoRooms();
  // The whole map known: without the operator there is nothing to do.
  Team team(world, {SE2(1.0, 1.0, 0.0), SE2(1.0, 3.0, 0.0)}, KnownMap(world, true));
  for (int k = 0; k < 5; ++k) team.Step();
  const Point2 target{7.0, 3.0};  // in the right room, beyond the crate
  team.planner.SetOperatorGoal(0, target);
  ASSERT_TRUE(team.planner.operator_goal(0).has_value());
  bool went = false, reached = false;
  double closest = 1e9;
  for (int k = 0; k < 600 && !reached; ++k) {
    const auto c = team.Step();
    closest = std::min(closest, (team.poses[0].translation() - target).Norm());
    if (c[0].state == "going to operator goal") {
      went = true;
      ASSERT_TRUE(c[0].goal_world.has_value());
      EXPECT_NEAR(c[0].goal_world->x, target.x, 1e-9);
      EXPECT_NEAR(c[0].goal_world->y, target.y, 1e-9);
      EXPECT_EQ(c[0].frontier, -1);
    }
    reached = c[0].note == "operator goal reached";
  }
  EXPECT_TRUE(went);
  ASSERT_TRUE(reached) << "closest " << closest << " m at t " << team.t;
  EXPECT_LT(closest, 0.3);  // the follower's goal tolerance, 0.25 m
  EXPECT_GT(team.poses[0].x(), 4.5) << "through the door";
  EXPECT_FALSE(team.planner.operator_goal(0).has_value());
  EXPECT_EQ(team.collisions, 0);
  // Afterwards it is the planner's again: nothing left to explore.
  std::string state;
  for (int k = 0; k < 200; ++k) state = team.Step()[0].state;
  EXPECT_EQ(state, "done");
}

TEST(ExplorerOperatorTest, APointThatCannotBeReachedIsGivenUpSayingSo) {
  const World world = TwoRooms();
  Team team(world, {SE2(1.0, 1.0, 0.0), SE2(1.0, 3.0, 0.0)}, KnownMap(world, false));
  for (int k = 0; k < 5; ++k) team.Step();
  team.planner.SetHeld(0, true);
  team.planner.SetOperatorGoal(0, {6.2, 1.2});  // inside the (unknown) crate: no path
  EXPECT_FALSE(team.planner.held(0)) << "a goal releases the robot";
  const auto c = team.Step();
  EXPECT_EQ(c[0].note, "operator goal unreachable");
  EXPECT_FALSE(team.planner.operator_goal(0).has_value());
  // It explores again at once: the door is the frontier left to it or its teammate.
  bool exploring = false;
  for (int k = 0; k < 20; ++k) {
    const auto s = team.Step()[0];
    exploring = exploring || s.state.rfind("going to frontier", 0) == 0;
  }
  EXPECT_TRUE(exploring);
  // The note is gone a few seconds later.
  for (int k = 0; k < 60; ++k) team.Step();
  EXPECT_EQ(team.Step()[0].note, "");
}

}  // namespace
}  // namespace manifold::exploration

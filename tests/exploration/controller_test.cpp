#include "exploration/controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_world.h"

namespace manifold::exploration {
namespace {

using geometry::Point2;
using geometry::SE2;
using testing::ScanOfPoints;

// Points of a wall across the whole front at x = distance (robot frame).
std::vector<Point2> WallAhead(double distance_m) {
  std::vector<Point2> points;
  for (double y = -3.0; y <= 3.0; y += 0.02) points.push_back({distance_m, y});
  return points;
}

TEST(ControllerTest, WheelSpeedsFollowTheP2atKinematicsAndLimits) {
  const ControllerOptions o;
  const WheelCommand straight = ToWheelSpeeds({0.5, 0.0}, o);
  EXPECT_NEAR(straight.left_radps, 0.5 / 0.13, 1e-9);
  EXPECT_NEAR(straight.right_radps, 0.5 / 0.13, 1e-9);
  const WheelCommand fast = ToWheelSpeeds({2.0, 0.0}, o);
  EXPECT_NEAR(fast.left_radps, 5.385, 1e-9);
  const WheelCommand left = ToWheelSpeeds({0.3, 1.0}, o);
  EXPECT_LT(left.left_radps, left.right_radps);
  const Velocity back = FromWheelSpeeds(left, o);
  EXPECT_NEAR(back.v_mps, 0.3, 1e-9);
  EXPECT_NEAR(back.omega_radps, 1.0, 1e-9);
  // Saturation keeps the curvature.
  const Velocity sat = FromWheelSpeeds(ToWheelSpeeds({1.0, 3.0}, o), o);
  EXPECT_NEAR(sat.omega_radps / sat.v_mps, 3.0, 1e-9);
  EXPECT_LE(std::max(std::abs(ToWheelSpeeds({1.0, 3.0}, o).left_radps),
                     std::abs(ToWheelSpeeds({1.0, 3.0}, o).right_radps)),
            5.385 + 1e-9);
}

TEST(ControllerTest, TurnsTowardsThePath) {
  PathFollower follower;
  follower.SetPath({{0.0, 0.0}, {2.0, 1.5}});  // ahead and to the left
  const ControlOutput left = follower.Update(SE2(0, 0, 0), nullptr, 0.0);
  EXPECT_LT(left.wheels.left_radps, left.wheels.right_radps);
  EXPECT_GT(left.velocity.v_mps, 0.1);
  follower.SetPath({{0.0, 0.0}, {2.0, -1.5}});  // to the right
  const ControlOutput right = follower.Update(SE2(0, 0, 0), nullptr, 0.1);
  EXPECT_GT(right.wheels.left_radps, right.wheels.right_radps);
  follower.SetPath({{0.0, 0.0}, {-2.0, 0.3}});  // behind: turn on the spot, to the left
  const ControlOutput behind = follower.Update(SE2(0, 0, 0), nullptr, 0.2);
  EXPECT_NEAR(behind.velocity.v_mps, 0.0, 1e-9);
  EXPECT_GT(behind.velocity.omega_radps, 0.5);
}

TEST(ControllerTest, ReachesTheGoalOfAPathInSimulation) {
  const ControllerOptions o;
  PathFollower follower(o);
  follower.SetPath({{0.0, 0.0}, {2.0, 0.0}, {2.0, 2.0}, {0.0, 2.0}});
  SE2 pose(0.0, 0.0, 0.0);
  double t = 0.0;
  for (; t < 30.0 && follower.state() != FollowState::kArrived; t += 0.1) {
    pose = testing::Drive(pose, follower.Update(pose, nullptr, t).wheels, 0.1, o);
  }
  EXPECT_EQ(follower.state(), FollowState::kArrived);
  EXPECT_NEAR(pose.x(), 0.0, o.goal_tolerance_m + 0.05);
  EXPECT_NEAR(pose.y(), 2.0, o.goal_tolerance_m + 0.05);
  EXPECT_LT(t, 20.0);  // about 6 m at up to 0.5 m/s
}

TEST(ControllerTest, StopsForAnObstacleInFrontAndTurnsAway) {
  PathFollower follower;
  follower.SetPath({{0.0, 0.0}, {5.0, 0.0}});
  const auto near_wall = ScanOfPoints(WallAhead(0.42));
  const ControlOutput stop = follower.Update(SE2(0, 0, 0), &near_wall, 0.0);
  EXPECT_NEAR(stop.velocity.v_mps, 0.0, 1e-9);
  EXPECT_GT(std::abs(stop.velocity.omega_radps), 0.5);
  EXPECT_EQ(stop.state, FollowState::kBlocked);
  // Far wall: full speed ahead.
  const auto far_wall = ScanOfPoints(WallAhead(4.0));
  const ControlOutput go = follower.Update(SE2(0, 0, 0), &far_wall, 0.1);
  EXPECT_GT(go.velocity.v_mps, 0.4);
  EXPECT_EQ(go.state, FollowState::kFollowing);
  // A post ahead and slightly to the left: steer right, around it.
  const auto post = ScanOfPoints({{0.8, 0.15}, {0.8, 0.2}, {0.8, 0.25}});
  const ControlOutput dodge = follower.Update(SE2(0, 0, 0), &post, 0.2);
  EXPECT_LT(dodge.velocity.omega_radps, -0.1);
  EXPECT_GT(dodge.velocity.v_mps, 0.0);
  EXPECT_EQ(dodge.state, FollowState::kAvoiding);
}

TEST(ControllerTest, StuckDetectionTriggersAfterTheWindowAndRecoveryRuns) {
  ControllerOptions o;
  PathFollower follower(o);
  follower.SetPath({{0.0, 0.0}, {5.0, 0.0}});
  const SE2 pose(0.0, 0.0, 0.0);  // wheels spin, the robot does not move
  double t = 0.0;
  for (; t < o.stuck_window_s - 0.3; t += 0.1) {
    ASSERT_NE(follower.Update(pose, nullptr, t).state, FollowState::kRecovering) << t;
  }
  ControlOutput out;
  for (; t < o.stuck_window_s + 0.5 && out.state != FollowState::kRecovering; t += 0.1) {
    out = follower.Update(pose, nullptr, t);
  }
  ASSERT_EQ(out.state, FollowState::kRecovering);
  EXPECT_LT(out.velocity.v_mps, 0.0);  // backing up first
  EXPECT_EQ(follower.recoveries(), 1);
  const double start = t;
  bool turned = false;
  for (; t < start + o.recovery_backup_s + o.recovery_turn_s + 0.5; t += 0.1) {
    out = follower.Update(pose, nullptr, t);
    turned =
        turned || (out.state == FollowState::kRecovering &&
                   std::abs(out.velocity.omega_radps) > 0.5 && std::abs(out.velocity.v_mps) < 1e-9);
  }
  EXPECT_TRUE(turned);
  EXPECT_EQ(out.state, FollowState::kFollowing);
}

TEST(ControllerTest, StuckDetectorIgnoresProgressAndIdleTime) {
  StuckDetector stuck(2.0, 0.2);
  for (double t = 0.0; t < 5.0; t += 0.1) EXPECT_FALSE(stuck.Update({0.3 * t, 0.0}, true, t));
  for (double t = 5.0; t < 10.0; t += 0.1) EXPECT_FALSE(stuck.Update({1.5, 0.0}, false, t));
  bool fired = false;
  for (double t = 10.0; t < 12.5; t += 0.1) fired = stuck.Update({1.5, 0.0}, true, t) || fired;
  EXPECT_TRUE(fired);
}

}  // namespace
}  // namespace manifold::exploration

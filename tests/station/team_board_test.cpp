// The team board gives each robot the others' latest positions, only those recent enough to
// mask, and forgets a robot that left.
#include "station/team_board.h"

#include <gtest/gtest.h>

namespace manifold::station {
namespace {

using geometry::Point2;

TEST(TeamBoard, GivesTheOthersLatestRecentPositions) {
  TeamBoard board;
  board.Publish(RobotId{0}, 10.0, {1.0, 2.0});
  board.Publish(RobotId{1}, 10.1, {3.0, 4.0});
  board.Publish(RobotId{1}, 10.2, {3.5, 4.0});
  board.Publish(RobotId{1}, 10.0, {9.0, 9.0});  // older than the one held: ignored
  board.Publish(RobotId{2}, 5.0, {7.0, 7.0});   // too old for a scan at 10.2
  const auto others = board.Others(RobotId{0}, 10.2, 0.25);
  ASSERT_EQ(others.size(), 1u);
  EXPECT_DOUBLE_EQ(others[0].x, 3.5);
  EXPECT_DOUBLE_EQ(others[0].y, 4.0);
  // A robot never sees itself; another sees robot 0.
  const auto of_1 = board.Others(RobotId{1}, 10.2, 0.25);
  ASSERT_EQ(of_1.size(), 1u);
  EXPECT_DOUBLE_EQ(of_1[0].x, 1.0);
  // Newer than the scan by more than the limit is no more use than older.
  EXPECT_TRUE(board.Others(RobotId{2}, 9.0, 0.25).empty());
}

TEST(TeamBoard, ForgetsAWithdrawnRobot) {
  TeamBoard board;
  board.Publish(RobotId{0}, 1.0, {0.0, 0.0});
  board.Publish(RobotId{1}, 1.0, {1.0, 0.0});
  board.Withdraw(RobotId{1});
  EXPECT_TRUE(board.Others(RobotId{0}, 1.0, 0.25).empty());
  EXPECT_EQ(board.Others(RobotId{1}, 1.0, 0.25).size(), 1u);
}

}  // namespace
}  // namespace manifold::station

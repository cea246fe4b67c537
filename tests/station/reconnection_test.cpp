#include "station/reconnection.h"

#include <gtest/gtest.h>

#include "fake_robot.h"

namespace manifold::station {
namespace {

using testing::FakeRobot;

struct Said {
  std::vector<std::string> lines;
  std::function<void(const std::string&)> sink() {
    return [this](const std::string& l) { lines.push_back(l); };
  }
};

FakeRobot Connected(const std::string& name) {
  FakeRobot r(name);
  EXPECT_TRUE(r.Connect().ok());
  return r;
}

TEST(HandleLostRobot, ALostRobotReconnectsAfterTheDelayAndRespawnsAtItsStartPoses) {
  FakeRobot robot = Connected("R1");
  RobotLife life;
  life.spawned = true;
  const std::map<std::string, geometry::SE2> starts{{"S1", geometry::SE2(1.0, 0.0, 0.0)}};
  Said said;
  const ReconnectPolicy policy{true, 1.5};
  HandleLostRobot(robot, life, policy, starts, 10.0, said.sink());
  EXPECT_TRUE(said.lines.empty());  // connected: nothing to do

  robot.session_ended = true;  // the connection is lost
  robot.status_.last_error = "connection reset";
  HandleLostRobot(robot, life, policy, starts, 10.0, said.sink());
  EXPECT_EQ(robot.joins, 1);
  EXPECT_EQ(life.state, "lost");
  EXPECT_TRUE(life.reconnect_pending);
  ASSERT_EQ(said.lines.size(), 1u);
  EXPECT_NE(said.lines[0].find("R1: lost (connection reset)"), std::string::npos);
  EXPECT_NE(said.lines[0].find("reconnecting in 1.5 s"), std::string::npos);

  HandleLostRobot(robot, life, policy, starts, 11.4, said.sink());
  EXPECT_EQ(robot.connects, 1);  // not yet
  HandleLostRobot(robot, life, policy, starts, 11.5, said.sink());
  EXPECT_EQ(robot.connects, 2);
  ASSERT_EQ(robot.spawned_with.size(), 1u);
  EXPECT_EQ(robot.spawned_with[0].count("S1"), 1u);
  EXPECT_FALSE(life.reconnect_pending);
  EXPECT_FALSE(life.gone);
  EXPECT_NE(said.lines.back().find("reconnecting and respawning (session 2)"), std::string::npos)
      << said.lines.back();  // the first session was 1
}

TEST(HandleLostRobot, WithoutReconnectionALostRobotIsGone) {
  FakeRobot robot = Connected("R2");
  RobotLife life;
  life.spawned = true;
  robot.session_ended = true;
  Said said;
  HandleLostRobot(robot, life, {false, 1.0}, {}, 0.0, said.sink());
  EXPECT_TRUE(life.gone);
  EXPECT_NE(said.lines.at(0).find("not reconnecting"), std::string::npos);
  HandleLostRobot(robot, life, {false, 1.0}, {}, 5.0, said.sink());
  EXPECT_EQ(robot.connects, 1);  // gone for good
}

TEST(HandleLostRobot, AReconnectionThatFailsLeavesTheRobotGone) {
  FakeRobot robot = Connected("R3");
  RobotLife life;
  life.spawned = true;
  robot.session_ended = true;
  Said said;
  HandleLostRobot(robot, life, {true, 0.0}, {}, 0.0, said.sink());
  robot.connect_ok = false;
  HandleLostRobot(robot, life, {true, 0.0}, {}, 0.0, said.sink());
  EXPECT_TRUE(life.gone);
  EXPECT_NE(said.lines.back().find("refused"), std::string::npos);
}

TEST(HandleLostRobot, ARobotNotSpawnedYetIsLeftAlone) {
  FakeRobot robot("R4");  // never connected: its session counts as ended
  RobotLife life;
  Said said;
  HandleLostRobot(robot, life, {true, 0.0}, {}, 0.0, said.sink());
  EXPECT_EQ(robot.joins, 0);
  EXPECT_TRUE(said.lines.empty());
}

}  // namespace
}  // namespace manifold::station

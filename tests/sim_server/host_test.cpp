// SimHost without sockets: lines in, lines out, stepped by hand on a synthetic world.
#include <gtest/gtest.h>

#include "host_fixture.h"
#include "sim/server/host_impl.h"
#include "test_client.h"

namespace manifold::sim::server::testing {
namespace {

TEST(SimHostTest, BannerNamesTheWorld) {
  SimHost host(Room(), SimOptions{}, 1);
  EXPECT_EQ(host.Connect(1), "NFO {Gametype BotDeathMatch} {Level room} {TimeLimit 0}\r\n");
}

TEST(SimHostTest, StreamsEachSensorAtItsRate) {
  SimHost host(Room(), SimOptions{}, 1);
  host.Connect(1);
  EXPECT_EQ(Handle(host, 1, "INIT {ClassName USARBot.P2AT} {Name R1} {Start start1}"), "");
  const auto lines = StepFor(host, 2.0)[1];
  EXPECT_NEAR(Count(lines, "{Type RangeScanner}"), 10, 1);
  EXPECT_NEAR(Count(lines, "STA {Time"), 20, 1);
  EXPECT_NEAR(Count(lines, "{Type GroundTruth}"), 20, 1);
  EXPECT_NEAR(Count(lines, "{Type Odometry}"), 20, 1);
  EXPECT_NEAR(Count(lines, "{Type INS}"), 20, 1);
  EXPECT_NEAR(Count(lines, "{Type RFID}"), 4, 1);
  EXPECT_NEAR(Count(lines, "{Type VictRFID}"), 4, 1);
}

TEST(SimHostTest, ConvertsWorldToWireFrame) {
  SimHost host(Room(), SimOptions{}, 1);
  host.Connect(1);
  Handle(host, 1, "INIT {ClassName USARBot.P2AT} {Name R1} {Location 5,-3,0} {Rotation 0,0,-0.4}");
  ASSERT_EQ(host.robot_count(), 1u);
  const auto truth = host.simulation().truth(*host.RobotOf(1));
  ASSERT_TRUE(truth);
  EXPECT_NEAR(truth->x(), 5.0, 1e-9);  // wire y right -> world y up
  EXPECT_NEAR(truth->y(), 3.0, 1e-9);
  EXPECT_NEAR(truth->theta(), 0.4, 1e-9);
  auto out = StepFor(host, 0.2);
  for (const auto& line : out[1]) {
    if (line.find("{Type GroundTruth}") == std::string::npos) continue;
    EXPECT_EQ(Segment(line, "Location"), "5.000,-3.000,0.000");  // UDK: FloatString(v, 3)
    const auto rpy = Vector3(Segment(line, "Orientation").value_or(""));
    ASSERT_TRUE(rpy);
    EXPECT_NEAR((*rpy)[2], -0.4, 1e-4);
  }
}

TEST(SimHostTest, RfidLocationIsRelativeToRobotInWireFrame) {
  SimHost host(Room(), SimOptions{}, 1);
  host.Connect(1);
  // Facing world +y at (3, 1): the tag at (3, 2) is 1 m straight ahead.
  Handle(host, 1,
         "INIT {ClassName USARBot.P2AT} {Name R1} {Location 3,-1,0} {Rotation 0,0,-1.5707963}");
  bool seen = false;
  auto out = StepFor(host, 1.0);
  for (const auto& line : out[1]) {
    if (line.find("{Type RFID}") == std::string::npos || line.find("{ID 7}") == std::string::npos)
      continue;
    const auto p = Vector3(Segment(line, "Location").value_or(""));
    ASSERT_TRUE(p) << line;
    EXPECT_NEAR((*p)[0], 1.0, 1e-3);
    EXPECT_NEAR((*p)[1], 0.0, 1e-3);
    seen = true;
  }
  EXPECT_TRUE(seen);
}

TEST(SimHostTest, EachClientGetsOnlyItsOwnRobot) {
  SimHost host(Room(), SimOptions{}, 1);
  host.Connect(1);
  host.Connect(2);
  host.Connect(3);  // never spawns
  Handle(host, 1, "INIT {ClassName USARBot.P2AT} {Name A} {Start Start1}");
  Handle(host, 2, "INIT {ClassName USARBot.P2AT} {Name B} {Start Start2}");
  auto out = StepFor(host, 0.5);
  EXPECT_EQ(out.count(3), 0u);
  for (const ClientId c : {ClientId{1}, ClientId{2}}) {
    const double expected_x = c == 1 ? 2.0 : 6.0;
    for (const auto& line : out[c]) {
      if (line.find("{Type GroundTruth}") == std::string::npos) continue;
      const auto p = Vector3(Segment(line, "Location").value_or(""));
      ASSERT_TRUE(p);
      EXPECT_NEAR((*p)[0], expected_x, 1e-3);
    }
  }
}

TEST(SimHostTest, IgnoresBadAndOutOfOrderCommands) {
  SimHost host(Room(), SimOptions{}, 1);
  host.Connect(1);
  EXPECT_EQ(Handle(host, 1, "DRIVE {Left 1} {Right 1}"), "");  // no robot yet
  EXPECT_EQ(Handle(host, 1, "NOSUCH {A b}"), "");
  EXPECT_EQ(Handle(host, 1, std::string("\x01\x02{{", 4)), "");
  EXPECT_EQ(Handle(host, 1, "INIT {ClassName USARBot.AirRobot} {Name X} {Start Start1}"), "");
  EXPECT_EQ(host.robot_count(), 0u);
  EXPECT_EQ(Handle(host, 1, "INIT {ClassName USARBot.P2AT} {Name X} {Start Nowhere}"), "");
  EXPECT_EQ(host.robot_count(), 0u);
  Handle(host, 1, "INIT {ClassName USARBot.P2AT} {Name X} {Start Start1}");
  Handle(host, 1, "INIT {ClassName USARBot.P2AT} {Name Y} {Start Start2}");  // one per connection
  EXPECT_EQ(host.robot_count(), 1u);
  EXPECT_EQ(Handle(host, 1, "DRIVE {Left nan} {Right 1}"), "");
  EXPECT_EQ(Handle(host, 1, "GETCONF {Type Camera}"), "");  // UDK: nothing
  EXPECT_EQ(Handle(host, 1, "GETCONF {Type RangeScanner} {Name Other}"), "");
  EXPECT_NE(Handle(host, 1, "getconf {type rangescanner} {name scanner1}"), "");
}

TEST(SimHostTest, ReleaserFailsWithoutRobotAndWhenEmpty) {
  SimOptions options;
  options.releaser.tags_per_robot = 1;
  SimHost host(Room(), options, 1);
  host.Connect(1);
  const std::string set = "SET {Type RFIDReleaser} {Name Gun} {Opcode Release}";
  EXPECT_EQ(Handle(host, 1, set), "");  // no robot: no reply, as for every robot command
  Handle(host, 1, "INIT {ClassName USARBot.P2AT} {Name R} {Start Start1}");
  EXPECT_NE(Handle(host, 1, set).find("{Status OK}"), std::string::npos);
  EXPECT_NE(Handle(host, 1, set).find("{Status Failed}"), std::string::npos);
  EXPECT_EQ(host.simulation().tags().size(), 2u);
}

TEST(SimHostTest, DisconnectRemovesTheRobotButKeepsItsTruth) {
  SimHost host(Room(), SimOptions{}, 1);
  host.Connect(1);
  Handle(host, 1, "INIT {ClassName USARBot.P2AT} {Name R} {Start Start1}");
  StepFor(host, 1.0);
  host.Disconnect(1);
  EXPECT_EQ(host.robot_count(), 0u);
  EXPECT_NEAR(static_cast<double>(host.truth().trajectories.at("R").size()), 5.0, 1.0);
  host.Connect(2);
  Handle(host, 2, "INIT {ClassName USARBot.P2AT} {Name R} {Start Start1}");
  EXPECT_EQ(host.robot_count(), 1u);
}

TEST(SimHostTest, FindsTheClientOfARobotByItsInitName) {
  SimHost host(Room(), SimOptions{}, 1);
  for (ClientId c : {1, 2, 3}) host.Connect(c);
  Handle(host, 1, "INIT {ClassName USARBot.P2AT} {Name Alpha} {Start Start1}");
  Handle(host, 2, "INIT {ClassName USARBot.P2AT} {Name Bravo} {Start Start2}");
  Handle(host, 3, "INIT {ClassName USARBot.P2AT} {Name Alpha} {Start Start2}");  // taken: fails
  EXPECT_EQ(host.ClientsOfRobot("Alpha"), std::vector<ClientId>{1});
  EXPECT_EQ(host.ClientsOfRobot("Bravo"), std::vector<ClientId>{2});
  EXPECT_TRUE(host.ClientsOfRobot("Charlie").empty());
  EXPECT_TRUE(host.ClientsOfRobot("alpha").empty());
  host.Disconnect(1);
  EXPECT_TRUE(host.ClientsOfRobot("Alpha").empty());
}

}  // namespace
}  // namespace manifold::sim::server::testing

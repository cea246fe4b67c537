// SimHost in each dialect (usarsim/dialect.h, PROTOCOL-NOTES.md): what it writes, what it
// answers and when, and the sensors a world configures. No sockets.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "host_fixture.h"
#include "sim/server/host_impl.h"
#include "test_client.h"
#include "usarsim/dialect.h"
#include "usarsim/laser.h"

namespace manifold::sim::server::testing {
namespace {

using usarsim::Dialect;

SimOptions In(Dialect dialect) {
  SimOptions o;
  o.dialect = usarsim::DialectName(dialect);
  return o;
}

const std::string kInit = "INIT {ClassName USARBot.P3AT} {Name R1} {Start Start1}";

// The first line of `lines` that contains `marker`, or "".
std::string First(const std::vector<std::string>& lines, const std::string& marker) {
  for (const auto& l : lines) {
    if (l.find(marker) != std::string::npos) return l;
  }
  return "";
}

TEST(DialectHost, UdkStatusAsUdkWritesItAndEchoesTheLight) {
  SimHost host(Room(), In(Dialect::kUdk), 1);
  host.Connect(1);
  Handle(host, 1, kInit);
  std::string sta = First(StepFor(host, 0.3)[1], "STA ");
  EXPECT_NE(sta.find("} {Battery "), std::string::npos) << sta;
  EXPECT_NE(sta.find("{Type GroundVehicle} {LightToggle False} {LightIntensity 100} "
                     "{FrontSteer 0} {RearSteer 0}"),
            std::string::npos)
      << sta;
  Handle(host, 1, "DRIVE {Left 0} {Right 0} {Light true}");
  EXPECT_NE(First(StepFor(host, 0.2)[1], "STA ").find("{LightToggle True}"), std::string::npos);
  Handle(host, 1, "DRIVE {Left 0} {Right 0} {Light True}");  // UDK: value == "true" only
  EXPECT_NE(First(StepFor(host, 0.2)[1], "STA ").find("{LightToggle False}"), std::string::npos);
  EXPECT_EQ(usarsim::DialectEvidence(*usarsim::Decode(sta)), Dialect::kUdk);
}

TEST(DialectHost, Ut2004StatusHasTypeFirstAndView) {
  SimHost host(Room(), In(Dialect::kUt2004), 1);
  host.Connect(1);
  Handle(host, 1, kInit);
  const std::string sta = First(StepFor(host, 0.3)[1], "STA ");
  EXPECT_EQ(sta.rfind("STA {Type GroundVehicle} {Time ", 0), 0u) << sta;
  EXPECT_NE(sta.find("{FrontSteer 0.0000} {RearSteer 0.0000} {LightToggle False} "
                     "{LightIntensity 0} {Battery "),
            std::string::npos)
      << sta;
  EXPECT_NE(sta.find("{View -1}"), std::string::npos) << sta;
  EXPECT_EQ(usarsim::DialectEvidence(*usarsim::Decode(sta)), Dialect::kUt2004);
}

TEST(DialectHost, LaserRangesHaveTwoDecimalsInUdkAndFourInUt2004) {
  for (Dialect d : {Dialect::kUdk, Dialect::kUt2004}) {
    SimHost host(Room(), In(d), 1);
    host.Connect(1);
    Handle(host, 1, kInit);
    const std::string scan = First(StepFor(host, 0.5)[1], "{Type RangeScanner}");
    const auto ranges = Segment(scan, "Range");
    ASSERT_TRUE(ranges) << scan;
    const std::string first = ranges->substr(0, ranges->find(','));
    EXPECT_EQ(first.size() - first.find('.') - 1, d == Dialect::kUdk ? 2u : 4u) << first;
    auto decoded = usarsim::Decode(scan);
    ASSERT_TRUE(decoded.ok());
    const auto& r = std::get<usarsim::RangeScannerReading>(*decoded);
    EXPECT_EQ(r.ranges_m.size(), 181u);
    EXPECT_TRUE(usarsim::ToLaserScan(r).ok());
  }
}

TEST(DialectHost, CommandsGetNoReplyBeforeInit) {
  for (Dialect d : {Dialect::kUdk, Dialect::kUt2004}) {
    SimHost host(Room(), In(d), 1);
    host.Connect(1);
    for (const char* line : {"GETCONF {Type Robot}", "GETGEO {Type RangeScanner}",
                             "SET {Type Odometry} {Name Odometry} {Opcode RESET}"}) {
      EXPECT_EQ(Handle(host, 1, line), "") << line;
    }
    EXPECT_NE(Handle(host, 1, "GETSTARTPOSES").find("NFO {StartPoses 2}"), std::string::npos);
    Handle(host, 1, kInit);
    EXPECT_NE(Handle(host, 1, "GETCONF {Type Robot}"), "");
  }
}

TEST(DialectHost, UnknownTypesAreSilentInUdkAndEmptyInUt2004) {
  SimHost udk(Room(), In(Dialect::kUdk), 1);
  SimHost ut(Room(), In(Dialect::kUt2004), 1);
  for (SimHost* host : {&udk, &ut}) {
    host->Connect(1);
    Handle(*host, 1, kInit);
  }
  EXPECT_EQ(Handle(udk, 1, "GETCONF {Type Camera}"), "");
  EXPECT_EQ(Handle(udk, 1, "GETGEO {Type RangeScanner} {Name Other}"), "");
  EXPECT_EQ(Handle(ut, 1, "GETCONF {Type Camera}"), "CONF {Type Camera}\r\n");
  EXPECT_EQ(Handle(ut, 1, "GETGEO {Type RangeScanner} {Name Other}"),
            "GEO {Type RangeScanner} {Name Other}\r\n");
  EXPECT_EQ(Handle(udk, 1, "GETCONF {Type robot}"), "");  // both compare "Robot" exactly
}

TEST(DialectHost, RobotConfAndGeoNameTheInitClass) {
  SimHost udk(Room(), In(Dialect::kUdk), 1);
  SimHost ut(Room(), In(Dialect::kUt2004), 1);
  for (SimHost* host : {&udk, &ut}) {
    host->Connect(1);
    Handle(*host, 1, kInit);
  }
  EXPECT_EQ(Handle(udk, 1, "GETCONF {Type Robot}"),
            "CONF {Name P3AT} {Type GroundVehicle} {SteeringType SkidSteered} {Mass 14.0000} "
            "{MaxSpeed 5.3850} {MaxTorque 60.0000} {MaxFrontSteer 0} {MaxRearSteer 0}\r\n");
  EXPECT_EQ(Handle(udk, 1, "GETGEO {Type Robot}"),
            "GEO {Type GroundVehicle} {Name P3AT} {Dimensions 0.2884,0.4712,0.0000} "
            "{COG 0.0000,0.0000,0.0000} {WheelRadius 0.1300} {WheelSeparation 0.4712} "
            "{WheelBase 0.2884}\r\n");
  EXPECT_EQ(Handle(ut, 1, "GETGEO {Type Robot}"),
            "GEO {Type GroundVehicle} {Name P3AT} {Dimensions 0.5238,0.4968,0.2913} "
            "{COG 0.0000,0.0000,0.0000} {WheelRadius 0.1300} {WheelSeparation 0.4712} "
            "{WheelBase 0.2884}\r\n");
}

TEST(DialectHost, SensorsDescribeThemselvesInEachDialect) {
  SimHost udk(Room(), In(Dialect::kUdk), 1);
  SimHost ut(Room(), In(Dialect::kUt2004), 1);
  for (SimHost* host : {&udk, &ut}) {
    host->Connect(1);
    Handle(*host, 1, kInit);
  }
  EXPECT_EQ(Handle(udk, 1, "GETGEO {Type RangeScanner}"),
            "GEO {Type RangeScanner} {Name Scanner1} {Location 0.14,0.00,-0.20} "
            "{Orientation 0.00,0.00,0.00}{Mount P3AT}\r\n");
  EXPECT_EQ(Handle(ut, 1, "GETGEO {Type RangeScanner}"),
            "GEO {Type RangeScanner} {Name Scanner1 Location 0.1440,0.0000,-0.2000 "
            "Orientation 0.0000,0.0000,0.0000 Mount HARD}\r\n");
  EXPECT_NE(Handle(udk, 1, "GETCONF {Type RangeScanner}").find("{Panning True} {Tilting False}"),
            std::string::npos);
  EXPECT_NE(Handle(ut, 1, "GETCONF {Type RangeScanner}").find("{Paning True} {Tilting False}"),
            std::string::npos);
  EXPECT_EQ(Handle(udk, 1, "GETCONF {Type Odometry}"),
            "CONF {Type Odometry} {Name Odometry} {ScanInterval 0.1000}\r\n");
  EXPECT_EQ(Handle(udk, 1, "GETCONF {Type INS}"),
            "CONF {Type INS} {Name INS} {ScanInterval 0.1000}\r\n");
  EXPECT_EQ(Handle(udk, 1, "GETGEO {Type INS}"),
            "GEO {Type INS} {Name INS} {Location 0.00,0.00,-0.20} "
            "{Orientation 0.00,0.00,0.00}{Mount P3AT}\r\n");
  EXPECT_EQ(Handle(udk, 1, "GETCONF {Type GroundTruth} {Name groundtruth}"),
            "CONF {Type GroundTruth} {Name GroundTruth} {ScanInterval 0.1000}\r\n");
  for (SimHost* host : {&udk, &ut}) {
    for (const char* get : {"GETCONF {Type Odometry}", "GETGEO {Type GroundTruth}",
                            "GETGEO {Type INS}", "GETCONF {Type RFID}"}) {
      const std::string reply = Handle(*host, 1, get);
      EXPECT_TRUE(usarsim::Decode(reply).ok()) << reply;
    }
  }
}

TEST(DialectHost, InsReportsItsMountAndAYawInZeroToTwoPi) {
  for (Dialect d : {Dialect::kUdk, Dialect::kUt2004}) {
    SimHost host(Room(), In(d), 1);
    host.Connect(1);
    // World yaw +1 rad (counter-clockwise) is wire yaw -1: written as 2 pi - 1.
    Handle(host, 1, "INIT {ClassName USARBot.P2AT} {Name R1} {Location 3,-3,0} {Rotation 0,0,-1}");
    const std::string ins = First(StepFor(host, 0.3)[1], "{Type INS}");
    EXPECT_EQ(ins.find("{Time"), std::string::npos) << ins;
    const auto loc = Vector3(Segment(ins, "Location").value_or(""));
    const auto rpy = Vector3(Segment(ins, "Orientation").value_or(""));
    ASSERT_TRUE(loc && rpy) << ins;
    EXPECT_NEAR((*loc)[2], -0.2, 1e-9);
    EXPECT_NEAR((*rpy)[2], 2.0 * std::numbers::pi - 1.0, 0.02);
  }
}

TEST(DialectHost, OdometryResetsAndInsTakesAPose) {
  for (Dialect d : {Dialect::kUdk, Dialect::kUt2004}) {
    SimHost host(Room(), In(d), 1);
    host.Connect(1);
    Handle(host, 1, kInit);
    Handle(host, 1, "DRIVE {Left 4} {Right 4}");
    StepFor(host, 1.0);
    const std::string reset = Handle(host, 1, "SET {Type Odometry} {Name Odometry} {Opcode RESET}");
    EXPECT_EQ(reset.empty(), d == Dialect::kUdk) << reset;  // UDK never answers SET
    if (d == Dialect::kUt2004) EXPECT_NE(reset.find("{Status OK}"), std::string::npos);
    Handle(host, 1, "DRIVE {Left 0} {Right 0}");
    const std::string odo = First(StepFor(host, 0.2)[1], "{Type Odometry}");
    const auto pose = Vector3(Segment(odo, "Pose").value_or(""));
    ASSERT_TRUE(pose) << odo;
    EXPECT_NEAR((*pose)[0], 0.0, 0.05) << "the robot coasts a little after the reset";
    Handle(host, 1, "SET {Type INS} {Name INS} {Opcode POSE} {Params 1.5,-2.5,0,0,0,0.5}");
    const std::string ins = First(StepFor(host, 0.2)[1], "{Type INS}");
    const auto loc = Vector3(Segment(ins, "Location").value_or(""));
    ASSERT_TRUE(loc) << ins;
    EXPECT_NEAR((*loc)[0], 1.5, 0.02);
    EXPECT_NEAR((*loc)[1], -2.5, 0.02);
  }
}

TEST(DialectHost, UdkNormalizedStaysUntilChangedAndUt2004ResetsIt) {
  for (Dialect d : {Dialect::kUdk, Dialect::kUt2004}) {
    SimHost host(Room(), In(d), 1);
    host.Connect(1);
    Handle(host, 1, kInit);
    Handle(host, 1, "DRIVE {Left 50} {Right 50} {Normalized true}");
    Handle(host, 1, "DRIVE {Left 2} {Right 2}");
    const auto info = host.simulation().info(*host.RobotOf(1));
    ASSERT_TRUE(info);
    const double max = host.simulation().options().robot.max_wheel_spin_rad_s;
    // UDK: 2 % of the maximum; UT2004: 2 rad/s.
    EXPECT_NEAR(info->left_rad_s, d == Dialect::kUdk ? 0.02 * max : 2.0, 1e-9);
  }
}

TEST(DialectHost, RescueSensorLinesByDialect) {
  SimOptions udk_options = In(Dialect::kUdk);
  udk_options.victim_parts.enabled = true;
  SimOptions ut_options = udk_options;
  ut_options.dialect = "ut2004";
  SimHost udk(Room(), udk_options, 1);
  SimHost ut(Room(), ut_options, 1);
  for (SimHost* host : {&udk, &ut}) {
    host->Connect(1);
    Handle(*host, 1, kInit);  // at (2, 2) facing +x: tag 7 1 m ahead, the victim 2 m ahead
  }
  const auto udk_lines = StepFor(udk, 2.0)[1];
  const auto ut_lines = StepFor(ut, 2.0)[1];
  const std::string udk_rfid = First(udk_lines, "{Type RFID}");
  EXPECT_NE(udk_rfid.find("{ID 7} {Location 1.00,0.00,0.00} {Orientation 0.00,0.00,0.00}"),
            std::string::npos)
      << udk_rfid;
  const std::string ut_rfid = First(ut_lines, "{Type RFIDTag}");
  EXPECT_EQ(ut_rfid, "SEN {Type RFIDTag} {Name RFID} {ID 7} {Location 1.00,0.00,0.00}");
  EXPECT_EQ(Count(ut_lines, "{Type RFID}"), 0);
  const std::string parts = First(ut_lines, "{Type VictSensor}");
  EXPECT_NE(parts.find("{PartName "), std::string::npos) << parts;
  EXPECT_EQ(parts.find("Orientation"), std::string::npos) << parts;
  EXPECT_NE(First(udk_lines, "{Type VictSensor}").find("} {Orientation 0.00,0.00,0.00}"),
            std::string::npos);
}

TEST(DialectHost, Ut2004SendsNoRfidLineWithoutATagInRange) {
  SimHost host(Room(), In(Dialect::kUt2004), 1);
  host.Connect(1);
  Handle(host, 1, "INIT {ClassName USARBot.P2AT} {Name R1} {Start Start2}");  // 4 m from tag 7
  EXPECT_EQ(Count(StepFor(host, 2.0)[1], "{Type RFIDTag}"), 0);
}

TEST(DialectHost, RobotsCarryOnlyTheConfiguredSensors) {
  SimOptions o;
  o.rfid.enabled = false;
  o.victim.enabled = false;
  o.odometry.enabled = false;
  o.laser.name = "lms200";
  SimHost host(Room(), o, 1);
  host.Connect(1);
  Handle(host, 1, kInit);
  const auto lines = StepFor(host, 2.0)[1];
  EXPECT_EQ(Count(lines, "{Type RFID}"), 0);
  EXPECT_EQ(Count(lines, "{Type VictRFID}"), 0);
  EXPECT_EQ(Count(lines, "{Type Odometry}"), 0);
  EXPECT_NEAR(Count(lines, "{Type RangeScanner} {Name lms200}"), 10, 1);
  EXPECT_EQ(Handle(host, 1, "GETCONF {Type RFID}"), "");
  EXPECT_EQ(Handle(host, 1, "GETGEO {Type Odometry}"), "");
  EXPECT_NE(Handle(host, 1, "GETCONF {Type RangeScanner}").find("{Name lms200}"),
            std::string::npos);
}

TEST(DialectHost, StartPosesCarryThePlayerStartHeight) {
  World world = Room();
  world.start_poses[0].z_m = 0.45;
  SimHost host(std::move(world), SimOptions{}, 1);
  host.Connect(1);
  auto poses = usarsim::Decode(Handle(host, 1, "GETSTARTPOSES"));
  ASSERT_TRUE(poses.ok());
  const auto& p = std::get<usarsim::NfoStartPoses>(*poses).poses;
  ASSERT_EQ(p.size(), 2u);
  EXPECT_NEAR(p[0].location.z, -0.45, 1e-9);  // wire z is down
  EXPECT_NEAR(p[1].location.z, 0.0, 1e-9);
}

TEST(DialectHost, UnknownStartTagIsRefused) {
  SimHost host(Room(), SimOptions{}, 1);
  host.Connect(1);
  EXPECT_EQ(Handle(host, 1, "INIT {ClassName USARBot.P2AT} {Name R1} {Start Nowhere}"), "");
  EXPECT_FALSE(host.Spawned(1));
  EXPECT_EQ(host.robot_count(), 0u);
}

// Issue 13: a restarted world's released tags must not reuse an earlier run's ids.
TEST(DialectHost, ReleasedTagIdsStartAtAPerRunBase) {
  std::vector<std::int64_t> first;
  for (std::int64_t run : {0, 1, 2}) {
    SimHost host(Room(), SimOptions{}, 1, HostOptions{0, run});
    host.Connect(1);
    Handle(host, 1, kInit);
    Handle(host, 1, "SET {Type RFIDReleaser} {Name Gun} {Opcode Release}");
    const auto tags = host.simulation().tags();
    ASSERT_EQ(tags.size(), 2u);
    EXPECT_EQ(tags.back().id, host.first_released_id());
    first.push_back(tags.back().id);
  }
  EXPECT_EQ(first, (std::vector<std::int64_t>{10000, 20000, 30000}));
  SimOptions same;
  same.releaser.per_run_ids = false;
  SimHost fixed(Room(), same, 1, HostOptions{0, 5});
  EXPECT_EQ(fixed.first_released_id(), 10000);
}

TEST(DialectHost, DeadRobotsAnswerNothing) {
  SimOptions o;
  o.robot.battery_life_s = 1.0;
  SimHost host(Room(), o, 1);
  host.Connect(1);
  Handle(host, 1, kInit);
  EXPECT_NE(Handle(host, 1, "GETCONF {Type Robot}"), "");
  const auto lines = StepFor(host, 2.0)[1];
  EXPECT_EQ(Handle(host, 1, "GETCONF {Type Robot}"), "");
  EXPECT_NE(First(lines, "STA ").find("{Battery"), std::string::npos);
}

}  // namespace
}  // namespace manifold::sim::server::testing

namespace manifold::sim::server::testing {
namespace {

// A real server spawns the bot on a later tick: what comes right after INIT gets nothing.
TEST(DialectHost, CommandsBeforeADelayedSpawnGetNoReply) {
  SimOptions o;
  o.server.spawn_delay_s = 0.1;
  SimHost host(Room(), o, 1);
  host.Connect(1);
  Handle(host, 1, kInit);
  EXPECT_TRUE(host.Spawned(1));  // for the idle timeout: it did send INIT
  EXPECT_EQ(host.robot_count(), 0u);
  EXPECT_EQ(Handle(host, 1, "GETCONF {Type RangeScanner}"), "");
  EXPECT_EQ(Handle(host, 1, kInit), "");  // a second INIT is still refused
  const auto lines = StepFor(host, 0.5)[1];
  EXPECT_EQ(host.robot_count(), 1u);
  EXPECT_NEAR(Count(lines, "{Type RangeScanner}"), 2, 1);  // from 0.1 s on, at 5 Hz
  EXPECT_NE(Handle(host, 1, "GETCONF {Type RangeScanner}"), "");
}

}  // namespace
}  // namespace manifold::sim::server::testing

#include "usarsim/messages.h"

#include <gtest/gtest.h>

#include <iostream>

#include "samples.h"

namespace manifold::usarsim {
namespace {

using testing::HaveSamples;
using testing::SampleLines;

#define SKIP_WITHOUT_SAMPLES() \
  if (!HaveSamples()) GTEST_SKIP() << "no samples in " << MANIFOLD_USARSIM_SAMPLES_DIR

TEST(Samples, EveryLineOfTheFourUsarsimFilesParses) {
  SKIP_WITHOUT_SAMPLES();
  std::size_t lines = 0, with_stray = 0;
  for (const std::string& file : testing::UsarsimSampleFiles()) {
    for (const std::string& line : SampleLines(file)) {
      ++lines;
      auto lenient = ParseLine(line, ParseOptions{.allow_stray_text = true});
      ASSERT_TRUE(lenient.ok()) << file << ": " << line << "\n" << lenient.error().Message();
      EXPECT_FALSE(lenient->segments.empty() && lenient->command.empty()) << line;
      if (!lenient->stray.empty()) {
        ++with_stray;  // quoted samples with a trailing "..." elision or a typo'd brace
        EXPECT_FALSE(ParseLine(line).ok()) << line;
      } else {
        EXPECT_TRUE(ParseLine(line).ok()) << line;
      }
    }
  }
  EXPECT_GE(lines, 150u);
  EXPECT_EQ(with_stray, 5u);
}

TEST(Samples, EveryUdkServerLineDecodes) {
  SKIP_WITHOUT_SAMPLES();
  const auto lines = SampleLines("udk-server-output-sample.txt");
  ASSERT_EQ(lines.size(), 21u);
  for (const std::string& line : lines) {
    auto m = Decode(line);
    EXPECT_TRUE(m.ok()) << line << "\n" << (m.ok() ? "" : m.error().Message());
  }
}

TEST(Samples, UdkServerLinesDecodeToTheRightValues) {
  SKIP_WITHOUT_SAMPLES();
  int scans = 0, confs = 0, geos = 0;
  for (const std::string& line : SampleLines("udk-server-output-sample.txt")) {
    auto m = Decode(line);
    ASSERT_TRUE(m.ok());
    if (auto* s = std::get_if<RangeScannerReading>(&*m)) {
      ++scans;
      EXPECT_EQ(s->name, "lms200");
      EXPECT_EQ(s->ranges_m.size(), 181u);
      EXPECT_NEAR(s->ranges_m[0], 9.38, 1e-9);
      EXPECT_NEAR(s->fov_rad, 3.1414, 1e-9);
      EXPECT_NEAR(*s->time_s, 477.8550, 1e-9);
    } else if (auto* c = std::get_if<RobotConf>(&*m)) {
      ++confs;
      EXPECT_EQ(c->name, "P3AT");
      EXPECT_NEAR(c->max_speed, 1.2999, 1e-9);
    } else if (auto* g = std::get_if<RobotGeo>(&*m)) {
      ++geos;
      EXPECT_NEAR(g->wheel_separation_m, 0.36, 1e-9);
    } else if (auto* sg = std::get_if<SensorGeo>(&*m); sg && sg->type == "RangeScanner") {
      ASSERT_EQ(sg->items.size(), 1u);
      EXPECT_NEAR(sg->items[0].pose.location.z, -0.20, 1e-9);
      EXPECT_EQ(sg->items[0].mount, "P3AT");
    } else if (auto* sta = std::get_if<Sta>(&*m)) {
      EXPECT_EQ(*sta->battery_s, 99999);
      EXPECT_FALSE(*sta->light_toggle);
    } else if (auto* rc = std::get_if<RangeScannerConf>(&*m)) {
      ASSERT_EQ(rc->items.size(), 1u);
      EXPECT_TRUE(*rc->items[0].panning);
      EXPECT_NEAR(rc->items[0].max_range_m, 20.0, 1e-9);
    }
  }
  EXPECT_EQ(scans, 1);
  EXPECT_EQ(confs, 1);
  EXPECT_EQ(geos, 1);
}

// Lines of the other files either decode or are refused with a where and a what; list the
// refused ones so a change in coverage shows.
TEST(Samples, OtherLinesDecodeOrFailCleanly) {
  SKIP_WITHOUT_SAMPLES();
  std::size_t decoded = 0, refused = 0;
  for (const std::string& file : testing::UsarsimSampleFiles()) {
    for (const std::string& line : SampleLines(file)) {
      auto m = Decode(line);
      if (m.ok()) {
        ++decoded;
        EXPECT_FALSE(MessageName(*m).empty());
        continue;
      }
      ++refused;
      EXPECT_FALSE(m.error().what.empty()) << line;
      EXPECT_FALSE(m.error().where.empty()) << line;
      std::cout << "  refused: " << m.error().Message() << "\n";
    }
  }
  EXPECT_GE(decoded, 105u);
  std::cout << "decoded " << decoded << ", refused " << refused << "\n";
}

// ---- encode -> decode round trips ---------------------------------------------------------

std::vector<Message> OneOfEach() {
  std::vector<Message> all;
  all.push_back(NfoBanner{"BotDeathMatch", "EmptyRoom", 20});
  all.push_back(NfoStartPoses{{{"Robot1", {-5.4734, 27.8247, 1.472}, {0, 0, -3.4361}},
                               {"ComStation", {1, 2, 1.472}, {0, 0, 0}}}});
  all.push_back(NfoStartPoses{});
  Sta sta;
  sta.time_s = 477.7582;
  sta.battery_s = 1199;
  sta.light_toggle = false;
  sta.light_intensity = 0;
  sta.front_steer_rad = 0;
  sta.rear_steer_rad = 0;
  sta.view = -1;
  sta.extra = {{"FRFlipper", "-0.0006"}};
  all.push_back(sta);
  all.push_back(RangeScannerReading{5.5, "Scanner1", 0.0174, 3.1415, {1.0, 2.5, 19.9999}});
  all.push_back(OdometryReading{44.5, "Odometry", 1.5, -2.25, 0.75});
  all.push_back(InsReading{std::nullopt, "INS", {{12.61, -2.68, 1.84}, {0, 0.1, 3.0}}});
  all.push_back(GroundTruthReading{1.25, "GroundTruth", {{0.5, -7.28, -0.26}, {0, 0, -1.5}}});
  all.push_back(RfidReading{
      2.0, "RFID", {{11137, {3.04, 4.52, 0.23}, "0"}, {11138, {2.71, 0.24, 0.23}, {}}}});
  all.push_back(VictRfidReading{2.0, "VictRFID", {{3, "Victim3", "alive", {1, 2, 0}}}});
  all.push_back(VictSensorReading{
      3.0, "VictSensor", {{"Leg", {2.05, 0.33, 0.46}}, {"Arm", {2.51, 0.44, 0.39}}}, false});
  all.push_back(VictSensorReading{3.0, "VictSensor", {}, true});
  all.push_back(TouchReading{1.0, {{"Sensor1", false}, {"Sensor2", true}}});
  all.push_back(EncoderReading{1.0, {{"ECLeft", 0}, {"ECRight", -5}}});
  all.push_back(SonarReading{1.0, {{"F1", 2.5098}, {"F2", 3.3153}}});
  all.push_back(GenericReading{
      "Tachometer", 477.855, "TachTest", {{"Vel", "0.0000,0.0000"}, {"Pos", "6.2832"}}});
  all.push_back(RobotConf{"GroundVehicle", "P2AT", "SkidSteered", 14, 5.385, 60, 0, 0});
  all.push_back(
      RobotGeo{"GroundVehicle", "P2AT", {0.5238, 0.4968, 0.2913}, {0, 0, 0}, 0.13, 0.4712, 0.2884});
  all.push_back(RangeScannerConf{{{"Scanner1", 20, 0.1, 0.0174, 3.1415, true, false}}});
  all.push_back(
      SensorGeo{"RangeScanner", {{"Scanner1", {{0.1439, 0, -0.092}, {0, 0, 0}}, "HARD", 2}}});
  all.push_back(GenericConf{"CONF", "RFID", {{"RFID", {{"MaxRange", "3.0000"}}}}});
  all.push_back(GenericConf{"GEO", "MisPkg", {{"Arm", {{"Link", "1"}, {"Location", "0,0,0"}}}}});
  all.push_back(Res{7.5, "RFIDReleaser", "Gun", "OK", {}});
  all.push_back(Init{"USARBot.P2AT", "Robot1", std::nullopt, Vec3{1, -1, 0.5}, Vec3{0, 0, 1.57}});
  all.push_back(Init{"USARBot.P3AT", "Robot2", std::string("Robot1"), std::nullopt, std::nullopt});
  all.push_back(Drive{1.5, -2.0, true, false, std::nullopt});
  all.push_back(GetStartPoses{});
  all.push_back(GetConf{"RangeScanner", std::string("Scanner1")});
  all.push_back(GetGeo{"Robot", std::nullopt});
  all.push_back(Set{"RFIDReleaser", "Gun", "Release", std::nullopt});
  return all;
}

TEST(RoundTrip, EveryMessageTypeEncodesThenDecodesToItself) {
  std::vector<bool> seen(std::variant_size_v<Message>, false);
  for (const Message& m : OneOfEach()) {
    const std::string line = Encode(m);
    ASSERT_GE(line.size(), 2u);
    EXPECT_EQ(line.substr(line.size() - 2), "\r\n") << line;
    EXPECT_EQ(line.find_first_of("\r\n"), line.size() - 2) << line;
    for (std::size_t i = 1; i + 1 < line.size(); ++i) {  // no exponent after a digit
      const bool digit = line[i - 1] >= '0' && line[i - 1] <= '9';
      EXPECT_FALSE(digit && (line[i] == 'e' || line[i] == 'E')) << line;
    }
    auto d = Decode(line);
    ASSERT_TRUE(d.ok()) << line << d.error().Message();
    EXPECT_EQ(d->index(), m.index()) << line;
    EXPECT_EQ(Encode(*d), line);  // a fixed point: every field survived at wire precision
    seen[m.index()] = true;
  }
  for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_TRUE(seen[i]) << "alternative " << i;
}

TEST(RoundTrip, ValuesSurviveAtWirePrecision) {
  auto gt =
      Decode(Encode(GroundTruthReading{1.25, "GT", {{0.123456, -7.28, -0.26}, {0, 0, -1.5}}}));
  ASSERT_TRUE(gt.ok());
  const auto& g = std::get<GroundTruthReading>(*gt);
  EXPECT_NEAR(g.pose.location.x, 0.123456, 0.5e-4);
  EXPECT_NEAR(g.pose.orientation.z, -1.5, 0.5e-4);
  auto drive = Decode(Encode(Drive{1.5, -2.0, true, std::nullopt, std::nullopt}));
  ASSERT_TRUE(drive.ok());
  EXPECT_NEAR(std::get<Drive>(*drive).right, -2.0, 1e-12);
  EXPECT_TRUE(*std::get<Drive>(*drive).normalized);
  EXPECT_NE(Encode(Drive{1, 1, true, {}, {}}).find("{Normalized true}"), std::string::npos);
}

TEST(Encode, UdkLayouts) {
  EXPECT_EQ(Encode(NfoBanner{"BotDeathMatch", "EmptyRoom", 20}),
            "NFO {Gametype BotDeathMatch} {Level EmptyRoom} {TimeLimit 20}\r\n");
  EXPECT_EQ(Encode(NfoStartPoses{{{"Robot1", {1, 2, 3}, {0, 0, 1}}, {"B", {0, 0, 0}, {0, 0, 0}}}}),
            "NFO {StartPoses 2} {Robot1 1.0000,2.0000,3.0000 0.0000,0.0000,1.0000 B "
            "0.0000,0.0000,0.0000 0.0000,0.0000,0.0000}\r\n");
  Sta sta;
  sta.time_s = 1.5;
  sta.battery_s = 1200;
  sta.light_toggle = false;
  sta.light_intensity = 0;
  sta.front_steer_rad = 0;
  sta.rear_steer_rad = 0;
  EXPECT_EQ(Encode(sta),
            "STA {Time 1.5000} {Battery 1200} {Type GroundVehicle} {LightToggle False} "
            "{LightIntensity 0} {FrontSteer 0} {RearSteer 0}\r\n");  // UDK's literal zeros
  EXPECT_EQ(
      Encode(RangeScannerReading{2.0, "Scanner1", 3.14159265 / 180, 3.14159265, {1.23456, 20}}),
      "SEN {Time 2.0000} {Type RangeScanner} {Name Scanner1} {Resolution 0.0174} {FOV 3.1415} "
      "{Range 1.2346,20.0000}\r\n");
  EXPECT_EQ(
      Encode(RangeScannerReading{std::nullopt, "S", 0.5, 1.0, {1.23456}}, {.range_decimals = 2}),
      "SEN {Type RangeScanner} {Name S} {Resolution 0.5000} {FOV 1.0000} {Range 1.23}\r\n");
  EXPECT_EQ(Encode(Set{"RFIDReleaser", "Gun", "Release", std::nullopt}),
            "SET {Type RFIDReleaser} {Name Gun} {Opcode Release}\r\n");
  EXPECT_EQ(Encode(GetStartPoses{}), "GETSTARTPOSES\r\n");
  EXPECT_EQ(Encode(Res{3.0, "RFIDReleaser", "Gun", "Failed", {}}),
            "RES {Time 3.0000} {Type RFIDReleaser} {Name Gun} {Status Failed}\r\n");
}

TEST(Encode, NamesWithSpacesOrBracesCannotBreakTheLine) {
  Init init{"USARBot.P2AT", "my robot}{x", std::nullopt, Vec3{0, 0, 0}, std::nullopt};
  const std::string line = Encode(init);
  auto d = Decode(line);
  ASSERT_TRUE(d.ok()) << line;
  EXPECT_EQ(std::get<Init>(*d).name, "my_robot__x");
}

TEST(MessageName, NamesTypes) {
  EXPECT_EQ(MessageName(RangeScannerReading{}), "SEN RangeScanner");
  EXPECT_EQ(MessageName(GenericReading{"Camera", {}, "", {}}), "SEN Camera");
  EXPECT_EQ(MessageName(Drive{}), "DRIVE");
}

}  // namespace
}  // namespace manifold::usarsim

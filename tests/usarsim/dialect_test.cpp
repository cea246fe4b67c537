// The two dialects (usarsim/dialect.h): layouts, number formats, detection, and real server
// lines (../shared/usarsim/samples) that decode and encode back to themselves.
#include "usarsim/dialect.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "samples.h"
#include "usarsim/laser.h"

namespace manifold::usarsim {
namespace {

using testing::HaveSamples;
using testing::SampleLines;

std::string Udk(const Message& m) { return Encode(m, ServerFormat(Dialect::kUdk, m)); }
std::string Ut(const Message& m) { return Encode(m, ServerFormat(Dialect::kUt2004, m)); }

// Our own zero is "0.00" where UnrealScript writes "-0.00" for a tiny negative value.
std::string WithoutNegativeZero(std::string line) {
  for (const char* z : {"-0.000", "-0.00"}) {
    for (std::size_t at = line.find(z); at != std::string::npos; at = line.find(z, at)) {
      const std::size_t end = at + std::string(z).size();
      const bool whole = end == line.size() || line[end] < '0' || line[end] > '9';
      if (whole) line.erase(at, 1);
      at += 1;
    }
  }
  return line;
}

TEST(DialectNames, ParseAndPrint) {
  EXPECT_EQ(ParseDialect("UDK"), Dialect::kUdk);
  EXPECT_EQ(ParseDialect("ut2004"), Dialect::kUt2004);
  EXPECT_EQ(ParseDialect("UT"), Dialect::kUt2004);
  EXPECT_FALSE(ParseDialect("ut3").has_value());
  EXPECT_FALSE(ParseDialect("").has_value());
  for (Dialect d : {Dialect::kUdk, Dialect::kUt2004}) EXPECT_EQ(ParseDialect(DialectName(d)), d);
}

Sta StatusOf(double time_s, std::int64_t battery) {
  Sta sta;
  sta.time_s = time_s;
  sta.battery_s = battery;
  sta.light_toggle = true;
  sta.light_intensity = 100;
  sta.front_steer_rad = 0.0;
  sta.rear_steer_rad = 0.0;
  return sta;
}

TEST(DialectLayout, StaInEachOrder) {
  Sta udk = StatusOf(12.3456, 1187);
  EXPECT_EQ(Udk(udk),
            "STA {Time 12.3456} {Battery 1187} {Type GroundVehicle} {LightToggle True} "
            "{LightIntensity 100} {FrontSteer 0} {RearSteer 0}\r\n");
  Sta ut = StatusOf(12.3456, 1187);
  ut.light_intensity = 0;
  ut.view = -1;
  EXPECT_EQ(Ut(ut),
            "STA {Type GroundVehicle} {Time 12.35} {FrontSteer 0.0000} {RearSteer 0.0000} "
            "{LightToggle True} {LightIntensity 0} {Battery 1187} {View -1}\r\n");
  for (const std::string& line : {Udk(udk), Ut(ut)}) {
    auto back = Decode(line);
    ASSERT_TRUE(back.ok()) << line;
    const Sta& s = std::get<Sta>(*back);
    EXPECT_EQ(*s.battery_s, 1187);
    EXPECT_NEAR(*s.time_s, 12.3456, 0.005);
    EXPECT_TRUE(*s.light_toggle);
  }
}

// Found by usarsim_fuzz: a repeated key kept as extra must not move ahead of the field it
// repeats, or the re-encoded line decodes the other value (here "99,99", not a Battery).
TEST(DialectLayout, RepeatedStaKeysStayBehindTheirFields) {
  const std::string line =
      "STA {Time 477.7582} {Battery 99999} {Type GroundVehicle} {LightToggleTime 477.7582} "
      "{Battery 99,99} {Type Ger 0} {RearSteer 0}";
  auto m = Decode(line);
  ASSERT_TRUE(m.ok());
  for (const std::string& again : {Udk(*m), Ut(*m)}) {
    auto back = Decode(again);
    ASSERT_TRUE(back.ok()) << again << back.error().Message();
    EXPECT_EQ(*std::get<Sta>(*back).battery_s, 99999) << again;
  }
}

TEST(DialectLayout, RobotConfStartsWithNameInUdkAndTypeInUt2004) {
  const RobotConf conf{"GroundVehicle", "P3AT", "SkidSteered", 14.0, 5.385, 60.0, 0.0, 0.0};
  EXPECT_EQ(Udk(conf),
            "CONF {Name P3AT} {Type GroundVehicle} {SteeringType SkidSteered} {Mass 14.0000} "
            "{MaxSpeed 5.3850} {MaxTorque 60.0000} {MaxFrontSteer 0} {MaxRearSteer 0}\r\n");
  EXPECT_EQ(Ut(conf),
            "CONF {Type GroundVehicle} {Name P3AT} {SteeringType SkidSteered} {Mass 14.0000} "
            "{MaxSpeed 5.3850} {MaxTorque 60.0000} {MaxFrontSteer 0.0000} "
            "{MaxRearSteer 0.0000}\r\n");
  for (const std::string& line : {Udk(conf), Ut(conf)}) {
    auto back = Decode(line);
    ASSERT_TRUE(back.ok()) << line;
    EXPECT_EQ(std::get<RobotConf>(*back).name, "P3AT");
  }
}

TEST(DialectLayout, SensorGeoFlatWithTouchingMountOrGrouped) {
  const SensorGeo geo{"RangeScanner", {{"Scanner1", {{0.144, 0, -0.2}, {0, 0, 0}}, "P2AT", {}}}};
  EXPECT_EQ(Udk(geo),
            "GEO {Type RangeScanner} {Name Scanner1} {Location 0.14,0.00,-0.20} "
            "{Orientation 0.00,0.00,0.00}{Mount P2AT}\r\n");
  SensorGeo hard = geo;
  hard.items[0].mount = "HARD";
  EXPECT_EQ(Ut(hard),
            "GEO {Type RangeScanner} {Name Scanner1 Location 0.1440,0.0000,-0.2000 "
            "Orientation 0.0000,0.0000,0.0000 Mount HARD}\r\n");
  for (const std::string& line : {Udk(geo), Ut(hard)}) {
    auto back = Decode(line);
    ASSERT_TRUE(back.ok()) << line;
    const GeoItem& item = std::get<SensorGeo>(*back).items.at(0);
    EXPECT_EQ(item.name, "Scanner1");
    EXPECT_NEAR(item.pose.location.z, -0.2, 1e-9);
  }
}

TEST(DialectLayout, LaserConfSpellsPanningByDialect) {
  const RangeScannerConf conf{{{"Scanner1", 20.0, 0.1, 0.0174, 3.1415, true, false}}};
  EXPECT_NE(Udk(conf).find("{Panning True} {Tilting False}"), std::string::npos) << Udk(conf);
  EXPECT_NE(Ut(conf).find("{Paning True} {Tilting False}"), std::string::npos) << Ut(conf);
  for (const std::string& line : {Udk(conf), Ut(conf)}) {
    auto back = Decode(line);
    ASSERT_TRUE(back.ok()) << line;
    EXPECT_TRUE(*std::get<RangeScannerConf>(*back).items.at(0).panning);
  }
}

TEST(DialectLayout, UdkRescueSensorsPairEveryLocationWithAnOrientation) {
  const RfidReading rfid{1.0, "RFID", {{10001, {1.5, -0.5, 0.0}, {}}, {10002, {0.2, 0.1, 0}, {}}}};
  const VictRfidReading vict{1.0, "VictRFID", {{9, "Victim9", "alive", {1.97, 0, 0}}}};
  const VictSensorReading parts{1.0, "VictSensor", {{"Head", {2.0, 0.1, 0.0}}}, false};
  for (const Message& m : std::vector<Message>{rfid, vict, parts}) {
    const std::string udk = Udk(m);
    std::size_t locations = 0, orientations = 0;
    for (std::size_t at = udk.find("{Location "); at != std::string::npos;
         at = udk.find("{Location ", at + 1)) {
      ++locations;
      orientations += udk.compare(udk.find('}', at) + 1, 14, " {Orientation ") == 0;
    }
    EXPECT_GT(locations, 0u) << udk;
    EXPECT_EQ(orientations, locations) << udk;
    EXPECT_EQ(Ut(m).find("Orientation"), std::string::npos) << Ut(m);
    auto back = Decode(udk);
    ASSERT_TRUE(back.ok()) << udk << back.error().Message();
    EXPECT_EQ(back->index(), m.index());
  }
  auto tags = Decode(Udk(rfid));
  ASSERT_EQ(std::get<RfidReading>(*tags).tags.size(), 2u);
  EXPECT_NEAR(std::get<RfidReading>(*tags).tags[1].location.x, 0.2, 1e-9);
}

TEST(DialectLayout, Ut2004RfidTagWithoutTimeAndNoVictimsWithoutName) {
  RfidReading tag{std::nullopt, "RFID", {{10001, {1.5, -0.5, 0.0}, {}}}, "RFIDTag"};
  EXPECT_EQ(Ut(tag), "SEN {Type RFIDTag} {Name RFID} {ID 10001} {Location 1.50,-0.50,0.00}\r\n");
  auto back = Decode(Ut(tag));
  ASSERT_TRUE(back.ok());
  const auto& r = std::get<RfidReading>(*back);
  EXPECT_EQ(r.type, "RFIDTag");
  EXPECT_FALSE(r.time_s.has_value());
  ASSERT_EQ(r.tags.size(), 1u);
  EXPECT_EQ(r.tags[0].id, 10001);
  const VictSensorReading none{5609.4467, "VictSensor", {}, true};
  EXPECT_EQ(Ut(none), "SEN {Time 5609.4467} {Type VictSensor} {Status NoVictims}\r\n");
  EXPECT_EQ(Udk(none),
            "SEN {Time 5609.4467} {Type VictSensor} {Name VictSensor} {Status NoVictims}\r\n");
}

TEST(DialectLayout, StartPosesOneSegmentOrOnePerPose) {
  const NfoStartPoses poses{
      {{"Start1", {1.5, -2.0, -0.3}, {0, 0, 1.2}}, {"Start2", {4.0, 1.0, -0.3}, {0, 0, 4.5}}}};
  EXPECT_EQ(Udk(poses),
            "NFO {StartPoses 2} {Start1 1.5000,-2.0000,-0.3000 0.0000,0.0000,1.2000 Start2 "
            "4.0000,1.0000,-0.3000 0.0000,0.0000,4.5000}\r\n");
  EXPECT_EQ(Ut(poses),
            "NFO {StartPoses 2} {Name Start1 Location 1.50,-2.00,-0.30 Orientation 0.00,0.00,1.20} "
            "{Name Start2 Location 4.00,1.00,-0.30 Orientation 0.00,0.00,4.50}\r\n");
  for (const std::string& line : {Udk(poses), Ut(poses)}) {
    auto back = Decode(line);
    ASSERT_TRUE(back.ok()) << line;
    const auto& p = std::get<NfoStartPoses>(*back).poses;
    ASSERT_EQ(p.size(), 2u);
    EXPECT_EQ(p[1].tag, "Start2");
    EXPECT_NEAR(p[1].location.z, -0.3, 1e-9);
    EXPECT_NEAR(p[1].rotation.z, 4.5, 1e-9);
  }
}

TEST(DialectFormat, UdkTruncatesRangesToTwoDecimals) {
  RangeScannerReading scan{3.0, "Scanner1", 0.0174, 3.1415, std::vector<double>(181, 9.3899)};
  scan.ranges_m[0] = 19.999;
  const std::string line = Udk(scan);
  EXPECT_NE(line.find("{Range 19.99,9.38,9.38"), std::string::npos) << line.substr(0, 120);
  EXPECT_NE(Ut(scan).find("{Range 19.9990,9.3899"), std::string::npos);
  EXPECT_NE(Ut(scan).find("SEN {Time 3.00} {Type RangeScanner}"), std::string::npos);
}

// Issue 13: a 0.25 degree laser printed as 0.0043 read back as 731 beams for 721.
TEST(DialectFormat, LaserAnglesKeepEnoughDigitsForTheBeamCount) {
  const double fov = std::numbers::pi;
  for (double deg : {1.0, 0.5, 0.25, 0.36, 0.1}) {
    const double res = deg * std::numbers::pi / 180.0;
    const int beams = BeamCount(fov, res);
    for (Dialect d : {Dialect::kUdk, Dialect::kUt2004}) {
      RangeScannerReading scan{1.0, "Scanner1", res, fov, std::vector<double>(beams, 5.0)};
      const Message m = scan;
      auto back = Decode(Encode(m, ServerFormat(d, m)));
      ASSERT_TRUE(back.ok());
      const auto& r = std::get<RangeScannerReading>(*back);
      EXPECT_EQ(BeamCount(r.fov_rad, r.resolution_rad), beams) << deg << " deg";
      LaserScanOptions exact;
      exact.max_count_mismatch = 0;
      EXPECT_TRUE(ToLaserScan(r, exact).ok()) << deg;
      const RangeScannerConf conf{{{"Scanner1", 20, 0.1, res, fov, true, false}}};
      auto c = Decode(Encode(Message(conf), ServerFormat(d, conf)));
      ASSERT_TRUE(c.ok());
      const auto& item = std::get<RangeScannerConf>(*c).items.at(0);
      EXPECT_EQ(BeamCount(item.fov_rad, item.resolution_rad), beams) << deg << " deg CONF";
    }
  }
  EXPECT_EQ(AngleDecimals(3.1415, 0.0174, 181), 4);
  EXPECT_EQ(AngleDecimals(std::numbers::pi, 0.25 * std::numbers::pi / 180.0, 721), 5);
}

TEST(DialectDetection, StaTellsTheDialect) {
  Sta udk = StatusOf(1.0, 1200);
  Sta ut = udk;
  ut.view = -1;
  EXPECT_EQ(DialectEvidence(udk), Dialect::kUdk);
  EXPECT_EQ(DialectEvidence(ut), Dialect::kUt2004);
  EXPECT_FALSE(DialectEvidence(Drive{1, 1, {}, {}, {}}).has_value());
  EXPECT_FALSE(DialectEvidence(RfidReading{1.0, "RFID", {}}).has_value());
  EXPECT_EQ(DialectEvidence(RfidReading{{}, "RFID", {}, "RFIDTag"}), Dialect::kUt2004);

  DialectDetector detector;
  EXPECT_FALSE(detector.Observe(NfoBanner{"BotDeathMatch", "office", 0}).has_value());
  EXPECT_EQ(detector.Observe(ut), Dialect::kUt2004);
  EXPECT_EQ(detector.Observe(udk), Dialect::kUt2004);  // decided: the first evidence holds
  EXPECT_EQ(detector.conflicts(), 1);
  detector.Reset();
  EXPECT_FALSE(detector.dialect().has_value());
  EXPECT_EQ(detector.Observe(*Decode("STA {Time 477.7582} {Battery 99999} {Type GroundVehicle} "
                                     "{LightToggle False} {LightIntensity 100} {FrontSteer 0} "
                                     "{RearSteer 0}")),
            Dialect::kUdk);
}

#define SKIP_WITHOUT_SAMPLES() \
  if (!HaveSamples()) GTEST_SKIP() << "no samples in " << MANIFOLD_USARSIM_SAMPLES_DIR

// Every line of real UDK output that manifold's UDK dialect also writes comes back identical
// (but for UnrealScript's "-0.00"): STA, the laser with its 181 2-decimal ranges, CONF/GEO.
TEST(DialectSamples, RealUdkLinesEncodeBackToThemselves) {
  SKIP_WITHOUT_SAMPLES();
  int same = 0;
  for (const std::string& line : SampleLines("udk-server-output-sample.txt")) {
    auto m = Decode(line);
    ASSERT_TRUE(m.ok()) << line;
    const bool ours =
        std::holds_alternative<Sta>(*m) || std::holds_alternative<RangeScannerReading>(*m) ||
        std::holds_alternative<InsReading>(*m) || std::holds_alternative<GroundTruthReading>(*m) ||
        std::holds_alternative<RangeScannerConf>(*m) || std::holds_alternative<RobotConf>(*m) ||
        (std::holds_alternative<SensorGeo>(*m) && std::get<SensorGeo>(*m).type != "Camera");
    if (!ours) continue;
    EXPECT_EQ(Udk(*m), WithoutNegativeZero(line) + "\r\n");
    EXPECT_EQ(DialectEvidence(*m).value_or(Dialect::kUdk), Dialect::kUdk) << line;
    ++same;
  }
  EXPECT_EQ(same, 10);
}

// The same for the UT2004-era lines NIST's MOAST client quotes.
TEST(DialectSamples, RealUt2004LinesEncodeBackToThemselves) {
  SKIP_WITHOUT_SAMPLES();
  const std::vector<std::string> wanted = {"STA {Type GroundVehicle} {Time 5609.45}",
                                           "SEN {Time 5609.4467} {Type VictSensor}",
                                           "SEN {Type INS}",
                                           "CONF {Type RangeScanner}",
                                           "GEO {Type RangeScanner}",
                                           "CONF {Type GroundVehicle}",
                                           "GEO {Type GroundVehicle}",
                                           "NFO {StartPoses"};
  int same = 0;
  for (const std::string& line : SampleLines("nist-moast-quoted-messages-ut2004-era.txt")) {
    bool take = false;
    for (const std::string& w : wanted) take = take || line.rfind(w, 0) == 0;
    if (!take) continue;
    auto m = Decode(line);
    ASSERT_TRUE(m.ok()) << line;
    EXPECT_EQ(Ut(*m), line + "\r\n");
    ++same;
  }
  EXPECT_EQ(same, 8);
}

}  // namespace
}  // namespace manifold::usarsim

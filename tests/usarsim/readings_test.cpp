// Decoding of the message shapes of PROTOCOL.md (SEN variants, NFO StartPoses layouts, STA,
// client commands) and the errors that name message and segment.
#include <gtest/gtest.h>

#include "usarsim/messages.h"

namespace manifold::usarsim {
namespace {

template <typename T>
T DecodeAs(const std::string& line) {
  auto m = Decode(line);
  EXPECT_TRUE(m.ok()) << line << "\n" << (m.ok() ? "" : m.error().Message());
  if (!m.ok() || !std::holds_alternative<T>(*m)) {
    ADD_FAILURE() << "wrong type for " << line;
    return T{};
  }
  return std::get<T>(*m);
}

TEST(Readings, RfidRepeatedTagsInOrder) {
  const auto r = DecodeAs<RfidReading>(
      "SEN {Time 1.5} {Type RFID} {Name RFID} {ID 11137} {Location 3.04,4.52,0.23} {Mem 0} "
      "{ID 11138} {Location 2.71,0.24,0.23}");
  EXPECT_EQ(r.name, "RFID");
  ASSERT_EQ(r.tags.size(), 2u);
  EXPECT_EQ(r.tags[0].id, 11137);
  EXPECT_EQ(*r.tags[0].mem, "0");
  EXPECT_EQ(r.tags[1].id, 11138);
  EXPECT_FALSE(r.tags[1].mem.has_value());
  EXPECT_NEAR(r.tags[1].location.x, 2.71, 1e-12);
  EXPECT_NEAR(*r.time_s, 1.5, 1e-12);
  EXPECT_TRUE(DecodeAs<RfidReading>("SEN {Type RFID} {Name RFID}").tags.empty());
}

TEST(Readings, VictRfidAndVictSensor) {
  const auto v = DecodeAs<VictRfidReading>(
      "SEN {Time 2} {Type VictRFID} {Name VictRFID} {ID 3} {Name Victim3} {Status alive} "
      "{Location 1,2,3} {ID 4} {Name Victim4} {Status dead} {Location 4,5,6}");
  EXPECT_EQ(v.name, "VictRFID");
  ASSERT_EQ(v.victims.size(), 2u);
  EXPECT_EQ(v.victims[1].name, "Victim4");
  EXPECT_EQ(v.victims[1].status, "dead");
  EXPECT_NEAR(v.victims[1].location.z, 6.0, 1e-12);
  const auto parts = DecodeAs<VictSensorReading>(
      "SEN {Type VictSensor} {Name VictimSensor} {PartName Leg} {Location 2.05,0.33,0.46} "
      "{PartName Arm} {Location 2.51,0.44,0.39}");
  ASSERT_EQ(parts.parts.size(), 2u);
  EXPECT_EQ(parts.parts[1].part_name, "Arm");
  EXPECT_FALSE(parts.no_victims);
  const auto none =
      DecodeAs<VictSensorReading>("SEN {Time 5609.4467} {Type VictSensor} {Status NoVictims}");
  EXPECT_TRUE(none.no_victims);
  EXPECT_TRUE(none.parts.empty());
}

TEST(Readings, GroupedAndFlatItemsDecodeAlike) {
  const auto grouped = DecodeAs<SonarReading>(
      "SEN {Time 1} {Type Sonar} {Name F1 Range 2.5098} {Name F2 Range 3.3}");
  const auto flat = DecodeAs<SonarReading>(
      "SEN {Time 1} {Type Sonar} {Name F1}  {Range 2.5098} {Name F2} {Range 3.3}");
  ASSERT_EQ(grouped.items.size(), 2u);
  ASSERT_EQ(flat.items.size(), 2u);
  EXPECT_EQ(grouped.items[1].name, flat.items[1].name);
  EXPECT_NEAR(grouped.items[1].range_m, flat.items[1].range_m, 1e-12);
  const auto touch = DecodeAs<TouchReading>(
      "SEN {Type Touch} {Name Sensor1 Touch False} {Name Sensor2 Touch true}");
  ASSERT_EQ(touch.items.size(), 2u);
  EXPECT_TRUE(touch.items[1].touch);
  const auto enc =
      DecodeAs<EncoderReading>("SEN {Type Encoder} {Name ECLeft Tick 0} {Name ECRight Tick -5}");
  ASSERT_EQ(enc.items.size(), 2u);
  EXPECT_EQ(enc.items[1].tick, -5);
}

TEST(Readings, OtherTypesAreGeneric) {
  const auto cam = DecodeAs<GenericReading>("SEN {Time 477.7743} {Type Camera} ");
  EXPECT_EQ(cam.type, "Camera");
  EXPECT_TRUE(cam.segments.empty());
  const auto tach = DecodeAs<GenericReading>(
      "SEN {Type Tachometer} {Name TachTest} {Vel 0.0000,0.0000} {Pos 6.2832,6.2832}");
  EXPECT_EQ(tach.name, "TachTest");
  ASSERT_EQ(tach.segments.size(), 2u);
  EXPECT_EQ(tach.segments[1].key, "Pos");
}

TEST(Nfo, ThreeStartPoseLayouts) {
  const auto udk = DecodeAs<NfoStartPoses>(
      "NFO {StartPoses 2} {Robot1 -5.4734,27.8247,1.4720 0.0000,0.0000,-3.4361 ComStation "
      "1.0000,2.0000,1.4720 0.0000,0.0000,0.0000}");
  ASSERT_EQ(udk.poses.size(), 2u);
  EXPECT_EQ(udk.poses[1].tag, "ComStation");
  EXPECT_NEAR(udk.poses[0].rotation.z, -3.4361, 1e-12);
  const auto gz =
      DecodeAs<NfoStartPoses>("NFO {StartPoses 2}{Point1 0,0,0.3 0,0,3.14}{Point2 1 2 3 0 0 1}");
  ASSERT_EQ(gz.poses.size(), 2u);
  EXPECT_NEAR(gz.poses[1].location.y, 2.0, 1e-12);
  EXPECT_NEAR(gz.poses[1].rotation.z, 1.0, 1e-12);
  const auto moast = DecodeAs<NfoStartPoses>(
      "NFO {StartPoses 2} {Name UnitLoader1 Location 10.24,3.54,10.05 Orientation 0.00,0.00,1.60} "
      "{Name UnitLoader2 Location 1,2,3 Orientation 0,0,0}");
  ASSERT_EQ(moast.poses.size(), 2u);
  EXPECT_EQ(moast.poses[0].tag, "UnitLoader1");
  EXPECT_NEAR(moast.poses[0].rotation.z, 1.6, 1e-12);
  EXPECT_TRUE(DecodeAs<NfoStartPoses>("NFO {StartPoses 0}").poses.empty());
  EXPECT_FALSE(Decode("NFO {StartPoses 3} {A 0,0,0 0,0,0}").ok());
  EXPECT_FALSE(Decode("NFO {StartPoses 1} {A 0,0,0 0,0}").ok());
  const auto banner =
      DecodeAs<NfoBanner>("NFO {Gametype BotDeathMatch} {Level DM-Factory_250} {TimeLimit 0}");
  EXPECT_EQ(banner.level, "DM-Factory_250");
}

TEST(Sta, Ut2004Layout) {
  const auto sta = DecodeAs<Sta>(
      "STA {Type GroundVehicle} {Time 48.22} {FrontSteer 0.0000} {RearSteer 0.0000} {FRFlipper "
      "-0.0006} "
      "{LightToggle False} {LightIntensity 0} {Battery 1196} {View -1}");
  EXPECT_EQ(*sta.battery_s, 1196);
  EXPECT_EQ(*sta.view, -1);
  ASSERT_EQ(sta.extra.size(), 1u);
  EXPECT_EQ(sta.extra[0].key, "FRFlipper");
  const auto bare = DecodeAs<Sta>("STA {Type staticplatform} {Time 5609.45}");
  EXPECT_FALSE(bare.battery_s.has_value());
}

TEST(ClientCommands, InitForms) {
  const auto loc = DecodeAs<Init>(
      "INIT {ClassName USARBot.P3AT} {Name Robot1} {Location .4, .4, 1.8} {Rotation 0 0 1}");
  EXPECT_EQ(loc.name, "Robot1");
  EXPECT_NEAR(loc.location->z, 1.8, 1e-12);
  EXPECT_NEAR(loc.rotation->z, 1.0, 1e-12);
  const auto start =
      DecodeAs<Init>("INIT {Classname USARBot.P2AT} {Name R} {Start Robot1} {Battery 3600}");
  EXPECT_EQ(*start.start, "Robot1");
  EXPECT_FALSE(start.location.has_value());
  EXPECT_FALSE(Decode("INIT {ClassName USARBot.P2AT} {Name R}").ok());
}

TEST(ClientCommands, DriveCaseAndDecimalComma) {
  const auto upper = DecodeAs<Drive>("DRIVE {RIGHT 1.0} {LEFT -1.0}");
  EXPECT_NEAR(upper.left, -1.0, 1e-12);
  const auto dutch = DecodeAs<Drive>("DRIVE {Left 1,00} {Right 1,50} {Normalized TRUE}");
  EXPECT_NEAR(dutch.right, 1.5, 1e-12);
  EXPECT_TRUE(*dutch.normalized);
  auto nan = Decode("DRIVE {Left NaN} {Right 1}");
  ASSERT_FALSE(nan.ok());
  EXPECT_EQ(nan.error().where, "DRIVE");
  EXPECT_NE(nan.error().what.find("segment Left"), std::string::npos);
  EXPECT_FALSE(Decode("DRIVE {Speed 3.0} {FrontSteer 0.523599}").ok());
}

TEST(ClientCommands, GetAndSet) {
  const auto conf = DecodeAs<GetConf>("GETCONF {Type Camera} {Name Cam1}");
  EXPECT_EQ(conf.type, "Camera");
  EXPECT_EQ(*conf.name, "Cam1");
  EXPECT_FALSE(DecodeAs<GetGeo>("GETGEO {Type Robot}").name.has_value());
  const auto set = DecodeAs<Set>("SET {Type RFIDReleaser} {Name Gun} {Opcode Release}");
  EXPECT_EQ(set.opcode, "Release");
  DecodeAs<GetStartPoses>("getstartposes");
}

TEST(ConfGeo, GroupedGeoAndGenericConf) {
  const auto geo = DecodeAs<SensorGeo>(
      "GEO {Type Sonar} {Name F1 Location 0.1850,-0.1150,0.0000 Orientation 0,0,-0.8727 Mount "
      "HARD} "
      "{Name F2 Location 0,0,0 Orientation 0,0,0 Mount HARD}");
  ASSERT_EQ(geo.items.size(), 2u);
  EXPECT_NEAR(geo.items[0].pose.orientation.z, -0.8727, 1e-12);
  const auto conf =
      DecodeAs<GenericConf>("CONF {Type Sonar} {Name R8} {MaxRange 5.0000} {BeamAngle 0.3491}");
  ASSERT_EQ(conf.items.size(), 1u);
  EXPECT_EQ(conf.items[0].fields.size(), 2u);
  const auto ut = DecodeAs<RangeScannerConf>(
      "CONF {Type RangeScanner} {Name Scanner1} {MaxRange 20.0000} {MinRange 0.1000} {Resolution "
      "0.0174} "
      "{Fov 3.1415} {Paning True} {Tilting False}");
  EXPECT_TRUE(*ut.items[0].panning);
  const auto res = DecodeAs<Res>("RES {Time 1} {Type RFID} {Name RFID} {status OK} {ID 5} {Mem x}");
  EXPECT_EQ(res.status, "OK");
  EXPECT_EQ(res.extra.size(), 2u);
}

TEST(Errors, NameMessageAndSegment) {
  auto e =
      Decode("SEN {Type RangeScanner} {Name S} {Resolution 0.0174} {FOV 3.14} {Range 1.0,abc}");
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error().where, "SEN RangeScanner");
  EXPECT_EQ(e.error().what, "segment Range: value 'abc' is not a number");
  auto missing = Decode("SEN {Type GroundTruth} {Name G} {Location 1,2,3}");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().Message(), "SEN GroundTruth: missing segment Orientation");
  auto unknown = Decode("MISSTA {Time 1} {Name Arm}");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().what.find("unknown command"), std::string::npos);
  auto parse = Decode("SEN {Type INS");
  ASSERT_FALSE(parse.ok());
  EXPECT_NE(parse.error().where.find("SEN"), std::string::npos);
}

}  // namespace
}  // namespace manifold::usarsim

// The one decoder of the live station and the replay: start poses by tag, a respawn starts a
// new track, RFID/victim locations come out in the REP-103 robot frame, bad lines are errors;
// readings that come before the laser's CONF / GEO replies wait for them; a scan gets the odometry
// of its own time.
#include "station/stream_decoder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <tuple>

#include "io/mission_report.h"
#include "io/session_log.h"
#include "station/replay.h"

namespace manifold::station {
namespace {

std::vector<StreamInput> Feed(StreamDecoder& d, const std::string& robot, const std::string& line) {
  std::vector<StreamInput> out;
  const Status st = d.Feed(robot, line, &out);
  EXPECT_TRUE(st.ok()) << line << ": " << (st.ok() ? "" : st.error().Message());
  return out;
}

const std::string kScan =
    "SEN {Time 1.5} {Type RangeScanner} {Name Scanner1} {Resolution 0.7854} {FOV 3.1416} "
    "{Range 1.0,2.0,3.0,4.0,5.0}";

// The same scan at another Time (the server's clock only goes forward).
std::string ScanAt(const std::string& time) {
  return "SEN {Time " + time +
         "} {Type RangeScanner} {Name Scanner1} {Resolution 0.7854} "
         "{FOV 3.1416} {Range 1.0,2.0,3.0,4.0,5.0}";
}

// A scan as the server sends it: the laser line, then the odometry line of the same Time.
std::vector<StreamInput> ScanWithOdometry(StreamDecoder& d, const std::string& robot,
                                          const std::string& pose = "0,0,0") {
  EXPECT_TRUE(Feed(d, robot, kScan).empty());  // held for its odometry
  return Feed(d, robot, "SEN {Time 1.5} {Type Odometry} {Name Odometry} {Pose " + pose + "}");
}

TEST(StreamDecoder, AScanCarriesTheStartPoseOfItsInitTagAndTheOdometryOfItsTime) {
  StreamDecoder d;
  Feed(d, "A", "NFO {StartPoses 2} {S1 1.0,2.0,0.0 0.0,0.0,0.5 S2 -3.0,4.0,0.0 0.0,0.0,0.0}");
  ASSERT_EQ(d.start_tags(), (std::vector<std::string>{"S1", "S2"}));
  Feed(d, "A", "INIT {ClassName USARBot.P2AT} {Name A} {Start S1}");
  Feed(d, "A", "SEN {Time 1.4} {Type Odometry} {Name Odometry} {Pose 0.1,0.05,0.0}");
  // The laser of Time 1.5 comes before the odometry of Time 1.5: the scan waits for it.
  auto events = ScanWithOdometry(d, "A", "0.5,0.25,0.1");
  ASSERT_EQ(events.size(), 1u);
  const auto& scan = std::get<ScanInput>(events[0]);
  EXPECT_EQ(scan.robot, "A");
  ASSERT_TRUE(scan.world_T_start.has_value());
  // Wire (x fwd, y right, yaw cw) -> world: y and yaw negated.
  EXPECT_NEAR(scan.world_T_start->x(), 1.0, 1e-9);
  EXPECT_NEAR(scan.world_T_start->y(), -2.0, 1e-9);
  EXPECT_NEAR(scan.world_T_start->theta(), -0.5, 1e-9);
  ASSERT_TRUE(scan.odom_T_robot.has_value());
  EXPECT_NEAR(scan.odom_T_robot->y(), -0.25, 1e-9);
  EXPECT_NEAR(scan.scan->timestamp_s, 1.5, 1e-12);
  EXPECT_EQ(scan.scan->ranges_m.size(), 5u);
  EXPECT_FALSE(scan.new_track);
}

// Odometry readings on both sides of the scan's time: it gets the interpolated pose. A scan
// whose odometry never comes is released by the next scan, the next INIT or Flush.
TEST(StreamDecoder, AScanGetsTheOdometryInterpolatedAtItsTimeOrIsReleasedWithout) {
  StreamDecoder d;
  Feed(d, "A", "SEN {Time 1.4} {Type Odometry} {Name Odometry} {Pose 1.0,0.0,0.0}");
  EXPECT_TRUE(Feed(d, "A", kScan).empty());
  auto events = Feed(d, "A", "SEN {Time 1.6} {Type Odometry} {Name Odometry} {Pose 2.0,0.0,0.0}");
  ASSERT_EQ(events.size(), 1u);
  const auto& scan = std::get<ScanInput>(events[0]);
  ASSERT_TRUE(scan.odom_T_robot.has_value());
  EXPECT_NEAR(scan.odom_T_robot->x(), 1.5, 1e-9);  // half way: Time 1.5
  // Two scans in a row: the first is released by the second, with the odometry it had.
  EXPECT_TRUE(Feed(d, "A", ScanAt("1.7")).empty());
  events = Feed(d, "A", ScanAt("1.8"));
  ASSERT_EQ(events.size(), 1u);
  EXPECT_NEAR(std::get<ScanInput>(events[0]).odom_T_robot->x(), 2.0, 1e-9);
  // The odometry of 1.9 releases the scan of 1.8, interpolated from 1.6 (x 2) to 1.9 (x 3).
  events = Feed(d, "A", "SEN {Time 1.9} {Type Odometry} {Name Odometry} {Pose 3.0,0.0,0.0}");
  ASSERT_EQ(events.size(), 1u);
  EXPECT_NEAR(std::get<ScanInput>(events[0]).odom_T_robot->x(), 2.0 + 2.0 / 3.0, 1e-9);
  // A server that sends the odometry of the scan's time first: the scan is not held.
  events = Feed(d, "A", ScanAt("1.9"));
  ASSERT_EQ(events.size(), 1u);
  EXPECT_NEAR(std::get<ScanInput>(events[0]).odom_T_robot->x(), 3.0, 1e-9);
  EXPECT_TRUE(Feed(d, "A", ScanAt("2.0")).empty());
  // The end of the stream releases the last one; a robot without a held scan gives nothing.
  std::vector<StreamInput> out;
  d.Flush("B", &out);
  EXPECT_TRUE(out.empty());
  d.Flush(&out);
  EXPECT_EQ(out.size(), 1u);
  d.Flush(&out);
  EXPECT_EQ(out.size(), 1u);
}

TEST(StreamDecoder, ASecondInitStartsANewTrackAtItsOwnPose) {
  StreamDecoder d;
  d.SetStartPoses({{"S1", geometry::SE2(1, 1, 0)}});
  Feed(d, "A", "INIT {ClassName USARBot.P2AT} {Name A} {Start S1}");
  EXPECT_FALSE(std::get<ScanInput>(ScanWithOdometry(d, "A")[0]).new_track);
  EXPECT_TRUE(Feed(d, "A", ScanAt("1.7")).empty());
  // The respawn releases the old track's held scan (as part of the old track).
  auto released = Feed(
      d, "A", "INIT {ClassName USARBot.P2AT} {Name A} {Location 5.0,-6.0,0.0} {Rotation 0,0,1.0}");
  ASSERT_EQ(released.size(), 1u);
  EXPECT_FALSE(std::get<ScanInput>(released[0]).new_track);
  EXPECT_TRUE(Feed(d, "A", ScanAt("1.8")).empty());
  std::vector<StreamInput> out;
  d.Flush("A", &out);
  ASSERT_EQ(out.size(), 1u);
  const auto again = std::get<ScanInput>(out[0]);
  EXPECT_TRUE(again.new_track);
  ASSERT_TRUE(again.world_T_start.has_value());
  EXPECT_NEAR(again.world_T_start->x(), 5.0, 1e-9);
  EXPECT_NEAR(again.world_T_start->y(), 6.0, 1e-9);
  EXPECT_NEAR(again.world_T_start->theta(), -1.0, 1e-9);
  EXPECT_FALSE(again.odom_T_robot.has_value());  // the old odometry belonged to the old track
  EXPECT_TRUE(Feed(d, "A", ScanAt("1.9")).empty());  // (the clock goes on: no earlier Time)
  const auto next = Feed(d, "A", "SEN {Time 1.9} {Type Odometry} {Name Odometry} {Pose 0,0,0}");
  ASSERT_EQ(next.size(), 1u);
  EXPECT_FALSE(std::get<ScanInput>(next[0]).new_track);
}

TEST(StreamDecoder, TagsAndVictimsAreSightingsInTheRobotFrame) {
  StreamDecoder d;
  auto tags = Feed(d, "A", "SEN {Time 2.0} {Type RFID} {Name RFID} {ID 7} {Location 1.0,0.5,0.0}");
  ASSERT_EQ(tags.size(), 1u);
  const auto& tag = std::get<SightingInput>(tags[0]);
  EXPECT_EQ(tag.landmark.type, LandmarkType::kRfid);
  EXPECT_EQ(tag.landmark.id, 7);
  EXPECT_NEAR(tag.robot_p_landmark.x, 1.0, 1e-9);
  EXPECT_NEAR(tag.robot_p_landmark.y, -0.5, 1e-9);  // wire y is to the right
  EXPECT_NEAR(tag.timestamp_s, 2.0, 1e-12);
  auto victims = Feed(d, "A",
                      "SEN {Time 2.2} {Type VictRFID} {Name VictRFID} {ID 3} {Name Victim3} "
                      "{Status alive} {Location 2.0,-1.0,0.0}");
  ASSERT_EQ(victims.size(), 2u);  // the sensor's report, then the victim it saw
  EXPECT_NEAR(std::get<VictimSensorInput>(victims[0]).timestamp_s, 2.2, 1e-12);
  const auto& v = std::get<SightingInput>(victims[1]);
  EXPECT_EQ(v.landmark.type, LandmarkType::kVictim);
  EXPECT_NEAR(v.robot_p_landmark.y, 1.0, 1e-9);
  EXPECT_EQ(v.info, "Victim3 alive");
}

TEST(StreamDecoder, AnUndecodableLineIsAnErrorAndChangesNothing) {
  StreamDecoder d;
  std::vector<StreamInput> out;
  EXPECT_FALSE(d.Feed("A", "SEN {Time 1} {Type RangeScanner} {Range 1,nan,3}", &out).ok());
  EXPECT_FALSE(d.Feed("A", "GARBAGE {", &out).ok());
  EXPECT_TRUE(out.empty());
  EXPECT_TRUE(d.start_poses().empty());
}

const std::string kGeo =
    "GEO {Type RangeScanner} {Name Scanner1} {Location 0.1440,0.0000,-0.2000} "
    "{Orientation 0.0000,0.0000,0.0000} {Mount HARD}";
const std::string kConf =
    "CONF {Type RangeScanner} {Name Scanner1} {MaxRange 20.0000} {MinRange 0.1000} "
    "{Resolution 0.7854} {Fov 3.1416} {Panning False} {Tilting False}";

void SpawnAndAsk(StreamDecoder& d) {
  d.SetStartPoses({{"S1", geometry::SE2(1, 1, 0)}});
  Feed(d, "A", "INIT {ClassName USARBot.P2AT} {Name A} {Start S1}");
  Feed(d, "A", "GETCONF {Type RangeScanner}");
  Feed(d, "A", "GETGEO {Type RangeScanner}");
}

// Seen live: the server streamed the first scan before its GEO reply; that scan, decoded
// without the mount, put the whole track 0.144 m behind the truth.
TEST(StreamDecoder, ReadingsBeforeTheLaserRepliesWaitForThemAndGetTheMount) {
  StreamDecoder d;
  SpawnAndAsk(d);
  EXPECT_TRUE(Feed(d, "A", kConf).empty());  // GEO still unanswered
  EXPECT_TRUE(Feed(d, "A", kScan).empty());
  EXPECT_TRUE(
      Feed(d, "A", "SEN {Time 1.5} {Type Odometry} {Name Odometry} {Pose 0.5,0,0}").empty());
  EXPECT_TRUE(
      Feed(d, "A", "SEN {Time 1.5} {Type RFID} {Name RFID} {ID 7} {Location 1,0,0}").empty());
  const auto released = Feed(d, "A", kGeo);
  ASSERT_EQ(released.size(), 2u);  // the scan, then the tag, in their order
  const auto& first = std::get<ScanInput>(released[0]);
  EXPECT_NEAR(first.scan->robot_T_laser.x(), 0.144, 1e-9);
  EXPECT_NEAR(first.scan->range_max_m, 20.0, 1e-9);
  ASSERT_TRUE(first.odom_T_robot.has_value());  // the odometry of its time, held with it
  EXPECT_NEAR(first.odom_T_robot->x(), 0.5, 1e-9);
  EXPECT_TRUE(std::holds_alternative<SightingInput>(released[1]));
  // From now on nothing waits for the replies.
  EXPECT_TRUE(Feed(d, "A", ScanAt("1.7")).empty());  // only for its odometry
  const auto next = Feed(d, "A", "SEN {Time 1.7} {Type Odometry} {Name Odometry} {Pose 0.7,0,0}");
  ASSERT_EQ(next.size(), 1u);
  const auto& scan = std::get<ScanInput>(next[0]);
  EXPECT_NEAR(scan.scan->robot_T_laser.x(), 0.144, 1e-9);
  EXPECT_NEAR(scan.odom_T_robot->x(), 0.7, 1e-9);
}

TEST(StreamDecoder, AServerThatNeverAnswersHoldsNoScanForever) {
  StreamDecoder d;
  SpawnAndAsk(d);
  for (int i = 0; i < StreamDecoder::kMaxHeldScans; ++i) EXPECT_TRUE(Feed(d, "A", kScan).empty());
  // All but the last one: it waits for its odometry (released by the next scan here).
  const auto released = Feed(d, "A", kScan);
  EXPECT_EQ(released.size(), static_cast<std::size_t>(StreamDecoder::kMaxHeldScans));
  for (const auto& e : released) {
    EXPECT_NEAR(std::get<ScanInput>(e).scan->robot_T_laser.x(), 0.0, 1e-12);  // no mount known
  }
  EXPECT_EQ(Feed(d, "A", kScan).size(), 1u);
}

TEST(StreamDecoder, FlushAndANewSpawnReleaseWhatWasHeld) {
  StreamDecoder d;
  SpawnAndAsk(d);
  Feed(d, "A", kScan);
  Feed(d, "A", kScan);
  std::vector<StreamInput> out;
  d.Flush("B", &out);  // another robot's: nothing
  EXPECT_TRUE(out.empty());
  d.Flush("A", &out);
  EXPECT_EQ(out.size(), 2u);
  out.clear();
  d.Flush(&out);
  EXPECT_TRUE(out.empty());  // released once

  SpawnAndAsk(d);  // a respawn: its scans start a new track
  Feed(d, "A", kScan);
  const auto before_init = Feed(d, "A", "INIT {ClassName USARBot.P2AT} {Name A} {Start S1}");
  ASSERT_EQ(before_init.size(), 1u);  // released before the INIT: it belongs to the old spawn
  EXPECT_TRUE(std::get<ScanInput>(before_init[0]).new_track);
}

TEST(StreamDecoder, ABadScanIsAnErrorWhenItComesEvenWhileReadingsWait) {
  StreamDecoder d;
  SpawnAndAsk(d);
  std::vector<StreamInput> out;
  // Decodable, but a scan of one beam.
  EXPECT_FALSE(d.Feed("A",
                      "SEN {Time 1.5} {Type RangeScanner} {Name Scanner1} {Resolution 0.7854} "
                      "{FOV 3.1416} {Range 1.0}",
                      &out)
                   .ok());
  d.Flush(&out);
  EXPECT_TRUE(out.empty());
}

// The cleared area needs every pose at which the victim sensor looked, also when it saw
// nobody, and its range, field of view and mount from the CONF / GEO replies.
TEST(StreamDecoder, EveryVictimSensorReportSaysWhenWithTheViewItsRepliesGave) {
  StreamDecoder d;
  auto before = Feed(d, "A", "SEN {Time 3.0} {Type VictRFID} {Name VictRFID}");
  ASSERT_EQ(before.size(), 1u);  // no victim, still a report
  const auto& unknown = std::get<VictimSensorInput>(before[0]);
  EXPECT_EQ(unknown.robot, "A");
  EXPECT_NEAR(unknown.timestamp_s, 3.0, 1e-12);
  EXPECT_FALSE(unknown.settings.range_m || unknown.settings.fov_rad ||
               unknown.settings.robot_T_sensor);
  EXPECT_TRUE(
      Feed(d, "A", "CONF {Type VictRFID} {Name VictRFID} {MaxRange 5.5} {FOV 0.6}").empty());
  EXPECT_TRUE(Feed(d, "A",
                   "GEO {Type VictRFID} {Name VictRFID} {Location 0.2,0.1,0} "
                   "{Orientation 0,0,0.5} {Mount HARD}")
                  .empty());
  const auto after = Feed(d, "A", "SEN {Time 3.5} {Type VictRFID} {Name VictRFID}");
  ASSERT_EQ(after.size(), 1u);
  const VictimSensorSettings& known = std::get<VictimSensorInput>(after[0]).settings;
  ASSERT_TRUE(known.range_m && known.fov_rad && known.robot_T_sensor);
  EXPECT_NEAR(*known.range_m, 5.5, 1e-12);
  EXPECT_NEAR(*known.fov_rad, 0.6, 1e-12);
  EXPECT_NEAR(known.robot_T_sensor->x(), 0.2, 1e-9);
  EXPECT_NEAR(known.robot_T_sensor->y(), -0.1, 1e-9);      // wire y is to the right
  EXPECT_NEAR(known.robot_T_sensor->theta(), -0.5, 1e-9);  // wire yaw is clockwise
  // A VictSensor (2007+ rules) keeps its own CONF (MOAST's HorizontalFOV), and a report without
  // parts still counts.
  Feed(d, "A",
       "CONF {Type VictSensor} {Name VictSensor} {MaxRange 4.0000} {HorizontalFOV 0.5} "
       "{VerticalFOV 0.6981}");
  const auto parts = Feed(d, "A", "SEN {Time 4.0} {Type VictSensor} {Status NoVictims}");
  ASSERT_EQ(parts.size(), 1u);
  const VictimSensorSettings& vs = std::get<VictimSensorInput>(parts[0]).settings;
  ASSERT_TRUE(vs.range_m && vs.fov_rad);
  EXPECT_NEAR(*vs.range_m, 4.0, 1e-12);
  EXPECT_NEAR(*vs.fov_rad, 0.5, 1e-12);
  EXPECT_FALSE(vs.robot_T_sensor);
}

// UT2004's VictSensor names no victim ({Name} is the sensor's): its parts come with the report,
// in the robot frame through the sensor's GEO mount (MOAST's grouped GEO; the manual's parts).
TEST(StreamDecoder, VictSensorPartsComeWithTheReportThroughTheSensorsMount) {
  StreamDecoder d;
  const std::string parts =
      "SEN {Time 5610.2} {Type VictSensor} {Name VictimSensor} {PartName Leg} "
      "{Location 2.05,0.33,0.46} {PartName Arm} {Location 2.51,0.44,0.39}";
  auto bare = Feed(d, "A", parts);  // no GEO yet: the sensor is taken at the robot's origin
  ASSERT_EQ(bare.size(), 1u);
  ASSERT_EQ(std::get<VictimSensorInput>(bare[0]).parts.size(), 2u);
  EXPECT_NEAR(std::get<VictimSensorInput>(bare[0]).parts[0].robot_p_part.x, 2.05, 1e-9);
  Feed(d, "A",
       "GEO {Type VictSensor} {Name VictSensor Location 0.0600,0.0000,-0.0087 Orientation "
       "0.0000,0.0000,0.0000 Mount CameraPanTilt_Link2}");
  const auto out = Feed(d, "A", parts);
  ASSERT_EQ(out.size(), 1u);  // no SightingInput: the parts carry no victim id
  const auto& report = std::get<VictimSensorInput>(out[0]);
  EXPECT_NEAR(report.timestamp_s, 5610.2, 1e-9);
  ASSERT_EQ(report.parts.size(), 2u);
  EXPECT_EQ(report.parts[0].part_name, "Leg");
  EXPECT_NEAR(report.parts[0].robot_p_part.x, 2.11, 1e-9);   // 2.05 + the 0.06 m mount
  EXPECT_NEAR(report.parts[0].robot_p_part.y, -0.33, 1e-9);  // wire y is to the right
  EXPECT_EQ(report.parts[1].part_name, "Arm");
  EXPECT_NEAR(report.parts[1].robot_p_part.x, 2.57, 1e-9);
  // A sensor yawed a quarter turn clockwise (wire yaw): 1 m ahead of it is 1 m to the right.
  Feed(d, "A",
       "GEO {Type VictSensor} {Name VictSensor Location 0.0000,0.0000,0.0000 Orientation "
       "0.0000,0.0000,1.5708 Mount HARD}");
  const auto turned = Feed(d, "A",
                           "SEN {Time 5611} {Type VictSensor} {Name VictSensor} {PartName Head} "
                           "{Location 1.00,0.00,0.10}");
  ASSERT_EQ(turned.size(), 1u);
  const auto& head = std::get<VictimSensorInput>(turned[0]).parts.at(0);
  EXPECT_NEAR(head.robot_p_part.x, 0.0, 1e-4);
  EXPECT_NEAR(head.robot_p_part.y, -1.0, 1e-4);
  const auto none = Feed(d, "A", "SEN {Time 5612} {Type VictSensor} {Status NoVictims}");
  ASSERT_EQ(none.size(), 1u);
  EXPECT_TRUE(std::get<VictimSensorInput>(none[0]).parts.empty());
}

TEST(StreamDecoder, AnAcceptedTagReleaseIsAnInputAFailedOneIsNot) {
  StreamDecoder d;
  const auto ok = Feed(d, "A", "RES {Time 7.25} {Type RFIDReleaser} {Name Gun} {Status OK}");
  ASSERT_EQ(ok.size(), 1u);
  EXPECT_EQ(std::get<TagReleaseInput>(ok[0]).robot, "A");
  EXPECT_NEAR(std::get<TagReleaseInput>(ok[0]).timestamp_s, 7.25, 1e-12);
  EXPECT_TRUE(Feed(d, "A", "RES {Time 8} {Type RFIDReleaser} {Name Gun} {Status Failed}").empty());
  EXPECT_EQ(RobotOf(ok[0]), "A");
}

// The hook for a server that dropped the laser requests (they came before the robot existed).
TEST(StreamDecoder, SaysWhenTheLaserRepliesAreOverdue) {
  StreamDecoder d;
  EXPECT_FALSE(d.AwaitingLaserReplies("A"));
  SpawnAndAsk(d);
  EXPECT_FALSE(d.AwaitingLaserReplies("A"));  // asked, nothing streams yet
  Feed(d, "A", kScan);
  EXPECT_TRUE(d.AwaitingLaserReplies("A"));
  Feed(d, "A", "GETCONF {Type RangeScanner}");  // asked again: still waiting
  EXPECT_TRUE(d.AwaitingLaserReplies("A"));
  Feed(d, "A",
       "CONF {Type RangeScanner} {Name Scanner1} {MaxRange 20.0} {MinRange 0.1} "
       "{Resolution 0.7854} {Fov 3.1416}");
  Feed(d, "A",
       "GEO {Type RangeScanner} {Name Scanner1} {Location 0.14,0,-0.2} {Orientation 0,0,0}");
  EXPECT_FALSE(d.AwaitingLaserReplies("A"));
}

// ---- recorded sessions of both dialects (tests/usarsim/data) -------------------------------

std::string FixturePath(const std::string& name) {
  return std::string(MANIFOLD_SOURCE_DIR) + "/tests/usarsim/data/" + name;
}

struct Decoded {
  std::vector<ScanInput> scans;
  int sightings = 0, errors = 0, victim_parts = 0;
  std::optional<usarsim::Dialect> dialect;
};

// Feeds every record of a session log (both directions, in order) through one decoder.
Decoded DecodeSession(const std::string& name, const std::string& robot) {
  std::ifstream in(FixturePath(name));
  EXPECT_TRUE(in.good()) << name;
  StreamDecoder d;
  std::vector<StreamInput> out;
  Decoded result;
  for (std::string text; std::getline(in, text);) {
    if (text.empty() || text[0] == '#') continue;
    auto record = io::ParseSessionRecord(text);
    if (!record) {
      ADD_FAILURE() << record.error().Message();
      continue;
    }
    result.errors += !d.Feed(record->robot, record->line, &out).ok();
  }
  d.Flush(&out);
  for (auto& e : out) {
    if (auto* scan = std::get_if<ScanInput>(&e)) result.scans.push_back(std::move(*scan));
    result.sightings += std::holds_alternative<SightingInput>(e);
    if (const auto* v = std::get_if<VictimSensorInput>(&e)) {
      result.victim_parts += static_cast<int>(v->parts.size());
    }
  }
  result.dialect = d.dialect(robot);
  return result;
}

// A robot's scans carry the laser mount of the GEO reply (even the first ones, which came
// before it), the odometry and the start pose, in both dialects. UDK writes the GEO vector
// with 2 decimals (string(vector)): the 0.144 m mount reads 0.14.
TEST(StreamDecoderSessions, BothDialectsOfOurSimulatorDecodeAlike) {
  for (const auto& [file, dialect, mount_x] :
       {std::tuple{"session-udk.log", usarsim::Dialect::kUdk, 0.14},
        std::tuple{"session-ut2004.log", usarsim::Dialect::kUt2004, 0.144}}) {
    const Decoded d = DecodeSession(file, "Robot1");
    EXPECT_EQ(d.errors, 0) << file;
    EXPECT_EQ(d.dialect, dialect) << file;
    ASSERT_GE(d.scans.size(), 25u) << file;
    for (const ScanInput& s : d.scans) {
      EXPECT_NEAR(s.scan->robot_T_laser.x(), mount_x, 1e-9) << file;
      EXPECT_EQ(s.scan->ranges_m.size(), 181u);
      EXPECT_TRUE(s.odom_T_robot.has_value());
      ASSERT_TRUE(s.world_T_start.has_value());
      EXPECT_NEAR(s.world_T_start->x(), 1.0, 1e-6) << file;  // testroom Start1
    }
    EXPECT_GT(d.sightings, 50) << file;
  }
}

TEST(StreamDecoderSessions, HandWrittenUt2004Session) {
  const Decoded d = DecodeSession("session-ut2004-handwritten.log", "Alpha");
  EXPECT_EQ(d.errors, 1);  // MISSTA
  EXPECT_EQ(d.dialect, usarsim::Dialect::kUt2004);
  ASSERT_EQ(d.scans.size(), 12u);
  EXPECT_NEAR(d.scans.front().scan->robot_T_laser.x(), 0.1439, 1e-9);  // grouped GEO
  ASSERT_TRUE(d.scans.front().world_T_start.has_value());
  EXPECT_NEAR(d.scans.front().world_T_start->y(), 1.0, 1e-9);  // {Location 1.00,-1.00,1.80}
  ASSERT_TRUE(d.scans.back().odom_T_robot.has_value());
  EXPECT_NEAR(d.scans.back().odom_T_robot->x(), 0.4, 1e-9);  // drove 0.4 m
  // RFID (with Mem) and RFIDTag tags, and two VictSensor reports of a Head and an Arm.
  EXPECT_EQ(d.sightings, 18);
  EXPECT_EQ(d.victim_parts, 4);
}

// `manifold replay` of each recorded session: one robot, every scan mapped.
TEST(StreamDecoderSessions, EachSessionReplays) {
  for (const char* file : {"session-udk.log", "session-ut2004.log"}) {
    const auto out = std::filesystem::temp_directory_path() /
                     ("manifold_dialect_replay_" + std::to_string(::getpid()) + "_" + file);
    std::filesystem::remove_all(out);
    auto summary = Replay(FixturePath(file), out.string(), ReplayOptions{});
    ASSERT_TRUE(summary.ok()) << file << ": " << summary.error().Message();
    EXPECT_EQ(summary->robots, 1u) << file;
    EXPECT_GE(summary->scans, 25u) << file;
    EXPECT_EQ(summary->lines_skipped, 0u) << file;
    EXPECT_GT(summary->landmark_sightings, 50u) << file;
    EXPECT_TRUE(std::filesystem::exists(out / "trajectories" / "Robot1.tum")) << file;
    std::filesystem::remove_all(out);
  }
}

// The hand-written UT2004 session's two VictSensor reports (a Head and an Arm each, no GEO)
// become one victim of the replay's report: at the parts' centroid from the robot's pose then,
// Start1 (1, 1) plus its 0.4 m of odometry: (1.4 + (2.65 + 3.11) / 2, 1 - (0.33 + 0.44) / 2).
TEST(StreamDecoderSessions, TheUt2004SessionsVictSensorPartsReplayToAReportedVictim) {
  const auto out = std::filesystem::temp_directory_path() /
                   ("manifold_victsensor_replay_" + std::to_string(::getpid()));
  std::filesystem::remove_all(out);
  ReplayOptions options;
  options.write_report = true;
  auto summary = Replay(FixturePath("session-ut2004-handwritten.log"), out.string(), options);
  ASSERT_TRUE(summary.ok()) << summary.error().Message();
  std::ifstream in(out / "report" / "victims.txt");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto rows = io::ParseVictimsTxt(text, "victims.txt");
  ASSERT_TRUE(rows.ok()) << rows.error().Message();
  ASSERT_EQ(rows->size(), 1u) << text;
  EXPECT_NE(text.find(", 0, VictSensor\n"), std::string::npos) << text;
  // 0.1 m: the scan matcher may move the made-up scans' poses a little off the odometry.
  EXPECT_NEAR((*rows)[0].world_p.x, 4.28, 0.1) << text;
  EXPECT_NEAR((*rows)[0].world_p.y, 0.615, 0.1) << text;
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace manifold::station

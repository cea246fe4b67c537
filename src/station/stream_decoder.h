// One decoder for the protocol lines of a mission, live or replayed: it turns each robot's lines
// (received and sent) into the events the SLAM consumes, so the live station and the replay of
// its session log see exactly the same scans, odometry, start poses and landmark sightings.
// Per robot it keeps the laser's CONF (range limits) and GEO (mount), the latest odometry and
// where the robot was spawned (INIT by start tag, looked up in the NFO StartPoses, or by
// location). A second INIT of a robot starts a new track. It also keeps the victim sensor's
// CONF and GEO (range, field of view, mount), and says when the victim sensor reported (with or
// without victims) and when a tag was released. Pure: no threads, no I/O.
//
// The laser's CONF and GEO are replies to the station's GETCONF / GETGEO, and a server may send
// the first readings before them (it streams sensors as soon as the robot is spawned; seen with
// our simulator under load). A scan decoded then would have no mount: the next scans, with the
// mount, would seem to have moved by it (0.144 m on a P2AT) and the whole track would be off by
// that much. So while a robot's GETCONF or GETGEO {Type RangeScanner} is unanswered, its
// readings (laser, odometry, tags, victims) are held and decoded in order once both replies are
// in, as if they had come first. A server that never answers releases them after
// kMaxHeldScans scans, with the laser settings known by then; Flush releases them at the end of
// a stream.
//
// Both USARSim dialects decode the same way (usarsim/dialect.h); the dialect of each robot's
// server is told from its first STA line (dialect()), for status and logs.
//
// The odometry of a scan is the odometry at the scan's Time: our simulator sends the laser line
// just before the odometry line of the same Time, so a scan is held until that reading comes
// (interpolated between readings when the times differ), or until the next scan, an INIT or
// the end of the stream, which give it the latest odometry known.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "common/ids.h"
#include "common/result.h"
#include "geometry/se2.h"
#include "scan/laser_scan.h"
#include "station/reading_validator.h"
#include "usarsim/dialect.h"
#include "usarsim/messages.h"

namespace manifold::station {

struct ScanInput {
  std::string robot;  // robot name ("robot" for a CARMEN log)
  std::shared_ptr<const scan::LaserScan> scan;
  std::optional<geometry::SE2> odom_T_robot;   // odometry pose at the scan, when known
  std::optional<geometry::SE2> world_T_start;  // where the robot started, when known
  // The first scan after the robot was spawned again: the SLAM starts a new component.
  bool new_track = false;
};

// An RFID tag or a victim seen by a robot, relative to the robot (REP-103 robot frame).
struct SightingInput {
  std::string robot;
  LandmarkId landmark;
  geometry::Point2 robot_p_landmark;
  double timestamp_s = 0.0;
  std::string info;  // victim name and status, empty for tags
};

// The victim sensor's view as its CONF and GEO replies say (PROTOCOL.md Part 2 §6.3-6.4:
// CONF {MaxRange} {FOV | Fov | HorizontalFOV}, GEO {Location} {Orientation}); unset while the
// server has not answered.
struct VictimSensorSettings {
  std::optional<double> range_m;
  std::optional<double> fov_rad;                // horizontal, full opening angle
  std::optional<geometry::SE2> robot_T_sensor;  // REP-103 robot frame
};

// One body part a VictSensor reported (UT2004, 2007-2010 rules): {PartName p} {Location x,y,z}.
// The Location is relative to the sensor (PROTOCOL.md Part 2: "Relative location, based on the
// sensor's position and rotation"); robot_p_part is it through the sensor's GEO mount when the
// server gave one (a sensor without GEO is taken at the robot's origin). The line names no
// victim (its {Name} is the sensor's): parts become victims by clustering (slam/victim_parts.h).
struct VictimPartInput {
  std::string part_name;  // Head, Chest, Arm, Hand, Pelvis, Leg, Foot
  geometry::Point2 robot_p_part;
};

// One report of a victim sensor (SEN VictRFID or VictSensor), with victims or without: the
// sensor looked from the robot's pose at this time (the cleared area of the judges' map). A
// VictSensor's parts come with it; a VictRFID's victims are SightingInputs beside it.
struct VictimSensorInput {
  std::string robot;
  double timestamp_s = 0.0;
  VictimSensorSettings settings;  // of this sensor, as known when it reported
  std::vector<VictimPartInput> parts;
};

// A tag the robot released: RES {Type RFIDReleaser} {Status OK} (the reply names no tag id).
struct TagReleaseInput {
  std::string robot;
  double timestamp_s = 0.0;
};

using StreamInput = std::variant<ScanInput, SightingInput, VictimSensorInput, TagReleaseInput>;
// The robot an input is of.
inline const std::string& RobotOf(const StreamInput& input) {
  return std::visit([](const auto& x) -> const std::string& { return x.robot; }, input);
}

class StreamDecoder {
 public:
  StreamDecoder();
  ~StreamDecoder();
  StreamDecoder(StreamDecoder&&) noexcept;
  StreamDecoder& operator=(StreamDecoder&&) noexcept;

  // Decodes one protocol line of `robot` (either direction) and appends what it yields to
  // `out`. An undecodable line is an Error (what only) and changes nothing; so is a reading the
  // robot's ReadingValidator refuses (IsRejection; counted in validation()).
  Status Feed(const std::string& robot, std::string_view line, std::vector<StreamInput>* out);
  // The same for a line already decoded (the live station decodes once and looks at RES too).
  Status Feed(const std::string& robot, const usarsim::Message& message,
            std::vector<StreamInput>* out);

  // Releases every held reading and scan (all robots, or one whose session ended) with the
  // laser settings and odometry known now.
  void Flush(std::vector<StreamInput>* out);
  void Flush(const std::string& robot, std::vector<StreamInput>* out);

  // Readings held for an unanswered GETCONF / GETGEO at most (5 s of a 5 Hz laser).
  static constexpr int kMaxHeldScans = 25;

  // What the robot's reading validator refused and reported so far; null before its first line.
  const ValidationStats* validation(const std::string& robot) const;
  // The dialect of the server this robot talks to, once its lines have told (nullopt before).
  std::optional<usarsim::Dialect> dialect(const std::string& robot) const;
  // True while the robot streams readings (held here) but its GETCONF / GETGEO {Type
  // RangeScanner} is unanswered. A real server drops commands that come before the robot
  // exists (the bot spawns a tick after INIT; `manifold sim` with server.spawn_delay_s), so
  // the robot session sends them again (laser_reask.h).
  bool AwaitingLaserReplies(const std::string& robot) const;

  // Start poses learnt elsewhere (the live station asks on one robot's connection only).
  void SetStartPoses(const std::map<std::string, geometry::SE2>& poses) { start_poses_ = poses; }
  // The tags of the last NFO StartPoses in the server's order.
  const std::vector<std::string>& start_tags() const { return start_tags_; }
  // The start poses of the last NFO StartPoses seen (world frame), by tag.
  const std::map<std::string, geometry::SE2>& start_poses() const { return start_poses_; }

 private:
  struct Robot;
  // Decodes one message with the robot's current settings (never holds).
  Status Decode(const std::string& robot_name, Robot& robot, const usarsim::Message& message,
                std::vector<StreamInput>* out);
  // Decodes the robot's held readings in order and stops waiting for replies.
  void Release(const std::string& robot_name, Robot& robot, std::vector<StreamInput>* out);
  std::map<std::string, geometry::SE2> start_poses_;
  std::vector<std::string> start_tags_;
  std::map<std::string, std::unique_ptr<Robot>> robots_;
};

}  // namespace manifold::station

#include "station/stream_decoder.h"

#include <algorithm>
#include <limits>

#include "usarsim/frames.h"
#include "usarsim/laser.h"
#include "usarsim/messages.h"
#include "usarsim/numbers.h"

namespace manifold::station {

struct StreamDecoder::Robot {
  std::optional<geometry::SE2> world_T_start;
  std::optional<geometry::SE2> odom;
  std::optional<double> odom_time_s;
  // The last scan, held until the odometry of its time arrives (the server sends the laser
  // line just before the odometry line of the same Time: without holding, every scan would
  // carry the odometry of 0.1 s before).
  std::optional<ScanInput> scan_held;
  usarsim::LaserScanOptions laser;
  bool scanned = false;        // a scan was emitted since the last INIT
  bool pending_new_track = false;
  double last_time_s = 0.0;    // latest sensor time, for readings without {Time}
  bool conf_pending = false;   // a GETCONF {Type RangeScanner} sent and not answered yet
  bool geo_pending = false;    // the same for GETGEO
  std::vector<usarsim::Message> waiting;  // readings that came while a reply was pending
  ReadingValidator validator;  // reading_validator.h: every reading is checked before decoding
  std::map<std::string, VictimSensorSettings> victim_sensors;  // by type: VictRFID, VictSensor
  usarsim::DialectDetector dialect;       // from the server's lines
};

StreamDecoder::StreamDecoder() = default;
StreamDecoder::~StreamDecoder() = default;
StreamDecoder::StreamDecoder(StreamDecoder&&) noexcept = default;
StreamDecoder& StreamDecoder::operator=(StreamDecoder&&) noexcept = default;

namespace {

// ToLaserScan's beam-count check is off: the validator allows what the printed FOV and
// Resolution allow (reading_validator.h), which a fixed +-2 cannot (a 0.25 degree laser).
constexpr int kBeamCountChecked = std::numeric_limits<int>::max() / 2;

// A robot-relative location on the wire (x forward, y right) in the REP-103 robot frame.
geometry::Point2 RobotPoint(const usarsim::Vec3& wire) {
  const usarsim::Vec3 p = usarsim::WireToWorldPoint(wire);
  return {p.x, p.y};
}

// Linear interpolation of a pose between a (time ta) and b (time tb) at t.
geometry::SE2 Interpolate(const geometry::SE2& a, double ta, const geometry::SE2& b, double tb,
                          double t) {
  const double f = tb > ta ? std::clamp((t - ta) / (tb - ta), 0.0, 1.0) : 1.0;
  const geometry::SE2 d = Between(a, b);
  return a * geometry::SE2(f * d.x(), f * d.y(), f * d.theta());
}

// "VictRFID" or "VictSensor" for a victim sensor's type (any case), else empty.
std::string VictimSensorType(const std::string& type) {
  for (const char* t : {"VictRFID", "VictSensor"}) {
    if (usarsim::EqualsIgnoreCase(type, t)) return t;
  }
  return {};
}

// MaxRange and the horizontal field of view of a victim sensor's CONF item (fields kept raw).
void ReadVictimConf(const usarsim::ConfItem& item, VictimSensorSettings& settings) {
  for (const usarsim::Segment& f : item.fields) {
    const auto v = usarsim::ParseReal(f.value);
    if (!v || *v <= 0.0) continue;
    if (usarsim::EqualsIgnoreCase(f.key, "MaxRange")) settings.range_m = *v;
    if (usarsim::EqualsIgnoreCase(f.key, "FOV") ||
        usarsim::EqualsIgnoreCase(f.key, "HorizontalFOV")) {
      settings.fov_rad = *v;
    }
  }
}

void ReleaseScan(std::optional<ScanInput>& held, std::vector<StreamInput>* out) {
  if (!held) return;
  out->push_back(std::move(*held));
  held.reset();
}

}  // namespace

Status StreamDecoder::Feed(const std::string& robot_name, std::string_view line,
                           std::vector<StreamInput>* out) {
  auto decoded = usarsim::Decode(line);
  if (!decoded) return decoded.error();
  return Feed(robot_name, *decoded, out);
}

Status StreamDecoder::Feed(const std::string& robot_name, const usarsim::Message& m,
                           std::vector<StreamInput>* out) {
  auto& slot = robots_[robot_name];
  if (!slot) slot = std::make_unique<Robot>();
  Robot& robot = *slot;
  robot.dialect.Observe(m);
  robot.laser.max_count_mismatch = kBeamCountChecked;
  if (Status admitted = robot.validator.Admit(m); !admitted) return admitted;

  if (const auto* get = std::get_if<usarsim::GetConf>(&m); get && get->type == "RangeScanner") {
    robot.conf_pending = true;
    return OkStatus();
  }
  if (const auto* get = std::get_if<usarsim::GetGeo>(&m); get && get->type == "RangeScanner") {
    robot.geo_pending = true;
    return OkStatus();
  }
  const bool reading = std::holds_alternative<usarsim::RangeScannerReading>(m) ||
                       std::holds_alternative<usarsim::OdometryReading>(m) ||
                       std::holds_alternative<usarsim::RfidReading>(m) ||
                       std::holds_alternative<usarsim::VictRfidReading>(m) ||
                       std::holds_alternative<usarsim::VictSensorReading>(m);
  if (robot.conf_pending || robot.geo_pending) {
    if (reading) {
      if (const auto* laser = std::get_if<usarsim::RangeScannerReading>(&m)) {
        // Checked now, so a bad line is reported as it comes and never held.
        if (auto scan = usarsim::ToLaserScan(*laser, robot.laser); !scan) return scan.error();
        const auto held_scans = std::count_if(
            robot.waiting.begin(), robot.waiting.end(), [](const usarsim::Message& w) {
              return std::holds_alternative<usarsim::RangeScannerReading>(w);
            });
        if (held_scans >= kMaxHeldScans) {
          Release(robot_name, robot, out);  // the server does not answer: go on without
          return Decode(robot_name, robot, m, out);
        }
      }
      robot.waiting.push_back(m);
      return OkStatus();
    }
    // A new spawn: what was held belongs to the one before.
    if (std::holds_alternative<usarsim::Init>(m)) Release(robot_name, robot, out);
  }
  Status st = Decode(robot_name, robot, m, out);
  if (std::holds_alternative<usarsim::RangeScannerConf>(m)) robot.conf_pending = false;
  const auto* geo = std::get_if<usarsim::SensorGeo>(&m);
  if (geo != nullptr && geo->type == "RangeScanner") robot.geo_pending = false;
  if (!robot.waiting.empty() && !robot.conf_pending && !robot.geo_pending) {
    Release(robot_name, robot, out);
  }
  return st;
}

std::optional<usarsim::Dialect> StreamDecoder::dialect(const std::string& robot) const {
  const auto it = robots_.find(robot);
  if (it == robots_.end()) return std::nullopt;
  return it->second->dialect.dialect();
}

bool StreamDecoder::AwaitingLaserReplies(const std::string& robot) const {
  const auto it = robots_.find(robot);
  if (it == robots_.end()) return false;
  const Robot& r = *it->second;
  return (r.conf_pending || r.geo_pending) && !r.waiting.empty();
}

void StreamDecoder::Release(const std::string& robot_name, Robot& robot,
                            std::vector<StreamInput>* out) {
  robot.conf_pending = robot.geo_pending = false;
  std::vector<usarsim::Message> waiting = std::move(robot.waiting);
  robot.waiting.clear();
  // Each was decodable when it was held and the laser settings only change its mount and
  // limits, so none fails here.
  for (const auto& m : waiting) static_cast<void>(Decode(robot_name, robot, m, out));
}

const ValidationStats* StreamDecoder::validation(const std::string& robot) const {
  const auto it = robots_.find(robot);
  return it == robots_.end() ? nullptr : &it->second->validator.stats();
}

void StreamDecoder::Flush(std::vector<StreamInput>* out) {
  for (auto& [name, robot] : robots_) Flush(name, out);
}

void StreamDecoder::Flush(const std::string& robot_name, std::vector<StreamInput>* out) {
  auto it = robots_.find(robot_name);
  if (it == robots_.end()) return;
  Release(robot_name, *it->second, out);
  ReleaseScan(it->second->scan_held, out);
}

Status StreamDecoder::Decode(const std::string& robot_name, Robot& robot,
                             const usarsim::Message& m, std::vector<StreamInput>* out) {
  if (const auto* poses = std::get_if<usarsim::NfoStartPoses>(&m)) {
    start_tags_.clear();
    for (const auto& p : poses->poses) {
      start_tags_.push_back(p.tag);
      start_poses_[p.tag] = usarsim::WireToWorldSE2(usarsim::Pose3{p.location, p.rotation});
    }
  } else if (const auto* init = std::get_if<usarsim::Init>(&m)) {
    ReleaseScan(robot.scan_held, out);  // the old track's last scan
    robot.world_T_start.reset();
    if (init->start && start_poses_.count(*init->start)) {
      robot.world_T_start = start_poses_[*init->start];
    } else if (init->location) {
      const usarsim::Vec3 rot = init->rotation.value_or(usarsim::Vec3{});
      robot.world_T_start = usarsim::WireToWorldSE2(usarsim::Pose3{*init->location, rot});
    }
    robot.odom.reset();
    robot.odom_time_s.reset();
    if (robot.scanned) robot.pending_new_track = true;
    robot.scanned = false;
  } else if (const auto* odo = std::get_if<usarsim::OdometryReading>(&m)) {
    const geometry::SE2 pose = robot.validator.CorrectOdometry(
        usarsim::WireToWorldSE2(odo->x_m, odo->y_m, odo->theta_rad));
    if (robot.scan_held) {
      const double t = robot.scan_held->scan->timestamp_s;
      if (!odo->time_s || *odo->time_s >= t) {
        // The odometry at the scan's time: this reading, or between the last one and this.
        const bool between = odo->time_s && *odo->time_s > t && robot.odom && robot.odom_time_s &&
                             *robot.odom_time_s <= t;
        robot.scan_held->odom_T_robot =
            between ? Interpolate(*robot.odom, *robot.odom_time_s, pose, *odo->time_s, t) : pose;
        ReleaseScan(robot.scan_held, out);
      }
    }
    robot.odom = pose;
    robot.odom_time_s = odo->time_s;
    if (odo->time_s) robot.last_time_s = *odo->time_s;
  } else if (const auto* conf = std::get_if<usarsim::RangeScannerConf>(&m)) {
    if (!conf->items.empty()) {
      const geometry::SE2 mount = robot.laser.robot_T_laser;
      robot.laser = usarsim::LaserOptionsFrom(conf->items.front());
      robot.laser.robot_T_laser = mount;
      robot.laser.max_count_mismatch = kBeamCountChecked;
    }
  } else if (const auto* geo = std::get_if<usarsim::SensorGeo>(&m)) {
    if (geo->type == "RangeScanner" && !geo->items.empty()) {
      robot.laser.robot_T_laser = usarsim::MountFromGeo(geo->items.front());
    }
    if (const std::string t = VictimSensorType(geo->type); !t.empty() && !geo->items.empty()) {
      robot.victim_sensors[t].robot_T_sensor = usarsim::MountFromGeo(geo->items.front());
    }
  } else if (const auto* conf = std::get_if<usarsim::GenericConf>(&m)) {
    const std::string t = VictimSensorType(conf->type);
    if (conf->command == "CONF" && !t.empty() && !conf->items.empty()) {
      ReadVictimConf(conf->items.front(), robot.victim_sensors[t]);
    }
  } else if (const auto* res = std::get_if<usarsim::Res>(&m)) {
    if (usarsim::EqualsIgnoreCase(res->type, "RFIDReleaser") &&
        usarsim::EqualsIgnoreCase(res->status, "OK")) {
      out->push_back(TagReleaseInput{robot_name, res->time_s.value_or(robot.last_time_s)});
    }
  } else if (const auto* parts = std::get_if<usarsim::VictSensorReading>(&m)) {
    const VictimSensorSettings& sensor = robot.victim_sensors["VictSensor"];
    VictimSensorInput report{robot_name, parts->time_s.value_or(robot.last_time_s), sensor, {}};
    const geometry::SE2 mount = sensor.robot_T_sensor.value_or(geometry::SE2());
    for (const auto& p : parts->parts) {
      report.parts.push_back({p.part_name, mount * RobotPoint(p.location)});
    }
    out->push_back(std::move(report));
  } else if (const auto* laser = std::get_if<usarsim::RangeScannerReading>(&m)) {
    auto scan = usarsim::ToLaserScan(*laser, robot.laser);
    if (!scan) return scan.error();
    robot.last_time_s = scan->timestamp_s;
    ReleaseScan(robot.scan_held, out);  // no odometry came for the previous one: it keeps the last
    const double t = scan->timestamp_s;
    robot.scan_held = ScanInput{robot_name,
                                  std::make_shared<const scan::LaserScan>(std::move(*scan)),
                                  robot.odom, robot.world_T_start, robot.pending_new_track};
    robot.pending_new_track = false;
    robot.scanned = true;
    // The odometry of this time came first (a server that sends it before the laser): no wait.
    if (robot.odom_time_s && *robot.odom_time_s >= t) ReleaseScan(robot.scan_held, out);
  } else if (const auto* rfid = std::get_if<usarsim::RfidReading>(&m)) {
    const double t = rfid->time_s.value_or(robot.last_time_s);
    for (const auto& tag : rfid->tags) {
      out->push_back(SightingInput{robot_name, LandmarkId{LandmarkType::kRfid, tag.id},
                                RobotPoint(tag.location), t, ""});
    }
  } else if (const auto* vict = std::get_if<usarsim::VictRfidReading>(&m)) {
    const double t = vict->time_s.value_or(robot.last_time_s);
    out->push_back(VictimSensorInput{robot_name, t, robot.victim_sensors["VictRFID"], {}});
    for (const auto& v : vict->victims) {
      out->push_back(SightingInput{robot_name, LandmarkId{LandmarkType::kVictim, v.id},
                                RobotPoint(v.location), t, v.name + " " + v.status});
    }
  }
  return OkStatus();
}

}  // namespace manifold::station

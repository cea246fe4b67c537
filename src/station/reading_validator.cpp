#include "station/reading_validator.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/text.h"
#include "usarsim/frames.h"

namespace manifold::station {

namespace {

constexpr std::string_view kRejected = "rejected ";

std::string Num(double v, int decimals = 2) { return FixedDecimals(v, decimals); }

bool Finite(const usarsim::Vec3& v) { return std::isfinite(v.x + v.y + v.z); }
double Norm(const usarsim::Vec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }

// One unit of the last decimal `v` was printed with: at most 1e-4 (USARSim prints scalars
// with 4 decimals, and "0.0200" reads back as 0.02), less when it has more digits (1e-9 at
// least).
double PrintedUnit(double v) {
  double unit = 1e-4;
  for (int d = 4; d < 9; ++d, unit /= 10.0) {
    const double scaled = std::fabs(v) / unit;
    if (std::fabs(scaled - std::round(scaled)) < 1e-6) return unit;
  }
  return unit;
}

}  // namespace

std::pair<long long, long long> BeamCountRange(double fov_rad, double resolution_rad, int slack) {
  const double uf = PrintedUnit(fov_rad), ur = PrintedUnit(resolution_rad);
  // UDK: N = floor(FOV / Resolution) + 1 of the unrounded values.
  const auto count = [](double fov, double res) {
    return static_cast<long long>(std::floor(fov / res + 1e-6)) + 1;
  };
  // Truncated, the true value is in [v, v + unit); rounded, within half a unit of v.
  const long long lo = count(std::max(0.0, fov_rad - uf / 2.0), resolution_rad + ur);
  const double res_lo = resolution_rad - ur / 2.0;
  const double hi_d = res_lo > 0.0 ? std::floor((fov_rad + uf) / res_lo + 1e-6) + 1.0 : 1e18;
  const long long hi = static_cast<long long>(std::min(hi_d, 1e18));
  return {lo - slack, hi + slack};
}

bool IsClientCommand(const usarsim::Message& m) {
  return std::holds_alternative<usarsim::Init>(m) || std::holds_alternative<usarsim::Drive>(m) ||
         std::holds_alternative<usarsim::Set>(m) ||
         std::holds_alternative<usarsim::GetStartPoses>(m) ||
         std::holds_alternative<usarsim::GetConf>(m) || std::holds_alternative<usarsim::GetGeo>(m);
}

std::optional<double> ReadingTime(const usarsim::Message& m) {
  if (const auto* r = std::get_if<usarsim::RangeScannerReading>(&m)) return r->time_s;
  if (const auto* r = std::get_if<usarsim::OdometryReading>(&m)) return r->time_s;
  if (const auto* r = std::get_if<usarsim::RfidReading>(&m)) return r->time_s;
  if (const auto* r = std::get_if<usarsim::VictRfidReading>(&m)) return r->time_s;
  return std::nullopt;
}

bool IsRejection(const Error& error) { return error.where.rfind(kRejected, 0) == 0; }

ReadingValidator::ReadingValidator(ReadingLimits limits) : limits_(limits) {}

Status ReadingValidator::Refuse(const std::string& what, const char* where) {
  ++stats_.rejected;
  stats_.last_problem = std::string(where) + ": " + what;
  return Error{what, std::string(kRejected) + where};
}

void ReadingValidator::Reset() {
  for (auto& t : last_time_s_) t.reset();
  latest_time_s_ = -1e300;
  backwards_run_ = 0;
  backwards_last_s_.reset();
  correction_ = geometry::SE2();
  odom_.reset();
  odom_time_s_.reset();
  jump_run_ = 0;
}

Status ReadingValidator::Admit(const usarsim::Message& m) {
  if (const auto* laser = std::get_if<usarsim::RangeScannerReading>(&m)) return CheckLaser(*laser);
  if (const auto* odo = std::get_if<usarsim::OdometryReading>(&m)) return CheckOdometry(*odo);
  if (const auto* conf = std::get_if<usarsim::RangeScannerConf>(&m)) return CheckConf(*conf);
  if (const auto* geo = std::get_if<usarsim::SensorGeo>(&m)) return CheckGeo(*geo);
  if (const auto* rfid = std::get_if<usarsim::RfidReading>(&m)) {
    for (const auto& tag : rfid->tags) {
      if (!Finite(tag.location) || Norm(tag.location) > limits_.max_sighting_m) {
        return Refuse("tag " + std::to_string(tag.id) + " is more than " +
                          Num(limits_.max_sighting_m, 0) + " m from the robot",
                      "SEN RFID");
      }
    }
    return CheckTime(kRfid, rfid->time_s, "SEN RFID");
  }
  if (const auto* vict = std::get_if<usarsim::VictRfidReading>(&m)) {
    for (const auto& v : vict->victims) {
      if (!Finite(v.location) || Norm(v.location) > limits_.max_sighting_m) {
        return Refuse("victim " + std::to_string(v.id) + " is more than " +
                          Num(limits_.max_sighting_m, 0) + " m from the robot",
                      "SEN VictRFID");
      }
    }
    return CheckTime(kVictim, vict->time_s, "SEN VictRFID");
  }
  if (const auto* poses = std::get_if<usarsim::NfoStartPoses>(&m)) {
    for (const auto& p : poses->poses) {
      if (!Finite(p.location) || !Finite(p.rotation) ||
          std::fabs(p.location.x) + std::fabs(p.location.y) > limits_.max_odometry_m) {
        return Refuse("start pose " + p.tag + " is not a finite pose within " +
                          Num(limits_.max_odometry_m, 0) + " m of the origin",
                      "NFO StartPoses");
      }
    }
    return OkStatus();
  }
  if (std::holds_alternative<usarsim::Init>(m)) Reset();  // a new spawn: odometry from 0
  return OkStatus();
}

Status ReadingValidator::CheckTime(Kind kind, std::optional<double> time_s, const char* where) {
  if (!time_s) return OkStatus();
  const double t = *time_s;
  if (!std::isfinite(t)) return Refuse("time is not finite", where);
  std::optional<double>& last = last_time_s_[kind];
  const bool backwards = last && t < *last - 1e-9;
  const bool jump = latest_time_s_ > -1e299 && t > latest_time_s_ + limits_.time_jump_s;
  if (!backwards && !jump) {
    if (last) backwards_run_ = 0;
    last = t;
    latest_time_s_ = std::max(latest_time_s_, t);
    return OkStatus();
  }
  // Off the clock so far: refused, unless the stream has kept to a new clock for a while.
  const bool continues = backwards_run_ > 0 && t >= *backwards_last_s_ - 1e-9 &&
                         t <= *backwards_last_s_ + limits_.time_jump_s;
  backwards_run_ = continues ? backwards_run_ + 1 : 1;
  backwards_last_s_ = t;
  const double from = backwards ? *last : latest_time_s_;
  if (backwards_run_ < limits_.reanchor_after) {
    if (backwards) {
      ++stats_.time_backwards;
      return Refuse("time " + Num(t, 3) + " s is before the last reading's " + Num(from, 3) + " s",
                    where);
    }
    ++stats_.time_jumps;
    return Refuse("time jumped forward by " + Num(t - from, 1) + " s (from " + Num(from, 3) + " s)",
                  where);
  }
  for (auto& lt : last_time_s_) lt.reset();
  odom_time_s_.reset();  // the next odometry step has no time to be measured against
  backwards_run_ = 0;
  ++stats_.reanchors;
  stats_.last_problem = std::string(where) + ": sensor time " +
                        (backwards ? "went back" : "jumped") + " from " + Num(from, 3) + " to " +
                        Num(t, 3) + " s; following the new clock";
  last = t;
  latest_time_s_ = t;
  return OkStatus();
}

Status ReadingValidator::CheckLaser(const usarsim::RangeScannerReading& r) {
  const char* where = "SEN RangeScanner";
  const std::size_t n = r.ranges_m.size();
  if (n < 2) return Refuse("fewer than 2 ranges", where);
  if (n > limits_.max_beams) {
    return Refuse(std::to_string(n) + " beams, more than " + std::to_string(limits_.max_beams),
                  where);
  }
  if (!std::isfinite(r.fov_rad) || !(r.fov_rad > 0.0) ||
      r.fov_rad > 2.0 * std::numbers::pi + 1e-3 || !std::isfinite(r.resolution_rad) ||
      !(r.resolution_rad > 0.0)) {
    return Refuse("FOV " + Num(r.fov_rad, 4) + " / Resolution " + Num(r.resolution_rad, 4) +
                      " is not a laser's fan",
                  where);
  }
  const auto [lo, hi] = BeamCountRange(r.fov_rad, r.resolution_rad, limits_.beam_count_slack);
  const auto count = static_cast<long long>(n);
  if (count < lo || count > hi) {
    return Refuse(std::to_string(n) + " ranges, but FOV " + Num(r.fov_rad, 4) + " and Resolution " +
                      Num(r.resolution_rad, 4) + " give " + std::to_string(lo) + " to " +
                      std::to_string(hi),
                  where);
  }
  const double upper =
      range_max_m_ ? *range_max_m_ * (1.0 + limits_.range_tolerance) + 0.05 : limits_.max_range_m;
  for (std::size_t i = 0; i < n; ++i) {
    const double v = r.ranges_m[i];
    if (!std::isfinite(v) || v > upper || v < -1.001) {
      return Refuse("range " + std::to_string(i) + " (" + Num(v, 3) + " m) is outside [-1, " +
                        Num(upper, 2) + "] m",
                    where);
    }
  }
  return CheckTime(kLaser, r.time_s, where);
}

// Whether a robot can drive from a to b in dt_s (unknown: a fixed bound on the distance).
bool ReadingValidator::StepAllowed(const geometry::SE2& a, const geometry::SE2& b,
                                   std::optional<double> dt_s) const {
  const double d = (b.translation() - a.translation()).Norm();
  if (!dt_s) return d <= limits_.max_step_no_time_m;
  const double dt = std::clamp(*dt_s, 0.0, limits_.max_gap_s);
  const double turn = std::fabs(geometry::AngleDiff(b.theta(), a.theta()));
  return d <= limits_.max_speed_mps * dt + limits_.odometry_slack_m &&
         turn <= limits_.max_turn_radps * dt + limits_.odometry_slack_rad;
}

Status ReadingValidator::CheckOdometry(const usarsim::OdometryReading& o) {
  const char* where = "SEN Odometry";
  if (!std::isfinite(o.x_m + o.y_m + o.theta_rad)) return Refuse("pose is not finite", where);
  if (std::fabs(o.x_m) + std::fabs(o.y_m) > limits_.max_odometry_m) {
    return Refuse("pose " + Num(o.x_m, 1) + ", " + Num(o.y_m, 1) + " is more than " +
                      Num(limits_.max_odometry_m, 0) + " m from its origin",
                  where);
  }
  if (Status st = CheckTime(kOdometry, o.time_s, where); !st) return st;
  const geometry::SE2 raw = usarsim::WireToWorldSE2(o.x_m, o.y_m, o.theta_rad);
  const geometry::SE2 pose = correction_ * raw;
  const auto dt = [&](const std::optional<double>& since) -> std::optional<double> {
    if (!o.time_s || !since) return std::nullopt;
    return *o.time_s - *since;
  };
  if (!odom_ || StepAllowed(*odom_, pose, dt(odom_time_s_))) {
    jump_run_ = 0;
    odom_ = pose;
    odom_time_s_ = o.time_s;
    return OkStatus();
  }
  // A step no robot drives: refused, unless the readings keep to the new frame for a while.
  const bool continues =
      jump_run_ > 0 && StepAllowed(correction_ * *jump_last_raw_, pose, dt(jump_last_time_s_));
  if (!continues) {
    jump_run_ = 0;
    jump_first_raw_ = raw;
  }
  ++jump_run_;
  jump_last_raw_ = raw;
  jump_last_time_s_ = o.time_s;
  const double step_m = (pose.translation() - odom_->translation()).Norm();
  if (jump_run_ < limits_.reanchor_after) {
    const auto since = dt(odom_time_s_);
    return Refuse("a step of " + Num(step_m, 2) + " m" +
                      (since ? " in " + Num(*since, 2) + " s" : std::string()) +
                      " is more than a robot drives",
                  where);
  }
  // Follow the new frame as if the robot had not moved between the last reading of the old
  // frame and the first of the new one.
  correction_ = *odom_ * jump_first_raw_->Inverse();
  odom_ = correction_ * raw;
  odom_time_s_ = o.time_s;
  jump_run_ = 0;
  ++stats_.reanchors;
  stats_.last_problem =
      std::string(where) + ": odometry jumped by " + Num(step_m, 2) + " m; following its new frame";
  return OkStatus();
}

Status ReadingValidator::CheckConf(const usarsim::RangeScannerConf& conf) {
  if (conf.items.empty()) return OkStatus();
  const auto& c = conf.items.front();
  if (!std::isfinite(c.min_range_m) || !std::isfinite(c.max_range_m) || c.min_range_m < 0.0 ||
      c.min_range_m >= c.max_range_m || c.max_range_m > limits_.max_range_m) {
    return Refuse("MinRange " + Num(c.min_range_m, 3) + " / MaxRange " + Num(c.max_range_m, 3) +
                      " m is not a range within [0, " + Num(limits_.max_range_m, 0) + "] m",
                  "CONF RangeScanner");
  }
  range_max_m_ = c.max_range_m;
  return OkStatus();
}

Status ReadingValidator::CheckGeo(const usarsim::SensorGeo& geo) {
  if (geo.type != "RangeScanner" || geo.items.empty()) return OkStatus();
  const usarsim::Pose3& p = geo.items.front().pose;
  if (!Finite(p.location) || !Finite(p.orientation) ||
      Norm(p.location) > limits_.max_mount_offset_m) {
    return Refuse("laser mount " + Num(Norm(p.location), 2) + " m from the robot, more than " +
                      Num(limits_.max_mount_offset_m, 1) + " m",
                  "GEO RangeScanner");
  }
  return OkStatus();
}

}  // namespace manifold::station

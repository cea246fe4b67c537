#include "io/carmen_profile.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace manifold::io {

namespace {

using geometry::SE2;

bool SamePose(const SE2& a, const SE2& b) {
  return std::abs(a.x() - b.x()) < 1e-9 && std::abs(a.y() - b.y()) < 1e-9 &&
         std::abs(geometry::AngleDiff(a.theta(), b.theta())) < 1e-9;
}

// Whether the first ODOM record after (nearly) every laser record repeats the laser's pose:
// GMapping's corrected logs, whose ODOM records restart from each corrected pose.
bool HasGmappingResets(const CarmenLog& log) {
  std::size_t followed = 0, repeated = 0;
  const LaserRecord* last = nullptr;
  for (const auto& record : log.records) {
    if (const auto* laser = std::get_if<LaserRecord>(&record)) {
      last = laser;
    } else if (last != nullptr) {
      ++followed;
      repeated += SamePose(std::get<OdomRecord>(record).pose, last->laser_pose) ? 1 : 0;
      last = nullptr;
    }
  }
  return followed > 0 && repeated * 10 >= followed * 9;
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

std::vector<const LaserRecord*> Lasers(const CarmenLog& log) {
  std::vector<const LaserRecord*> out;
  for (const auto& record : log.records) {
    if (const auto* laser = std::get_if<LaserRecord>(&record)) out.push_back(laser);
  }
  return out;
}

}  // namespace

const char* ToString(TimeQuality q) {
  switch (q) {
    case TimeQuality::kUsable: return "usable";
    case TimeQuality::kZero: return "all zero";
    case TimeQuality::kConstant: return "constant";
    case TimeQuality::kNotIncreasing: return "not increasing";
    case TimeQuality::kWrapped: return "wrapped";
  }
  return "?";
}

std::vector<std::optional<SE2>> ScanOdometry(const CarmenLog& log, bool* resets_out) {
  const bool resets = log.counts.odom > 0 && HasGmappingResets(log);
  if (resets_out != nullptr) *resets_out = resets;
  std::vector<std::optional<SE2>> out;
  std::optional<SE2> chained, last_raw;
  const LaserRecord* after = nullptr;  // the laser record the next ODOM record follows
  bool measured = true;  // a raw ODOM record came since the last laser record
  for (const auto& record : log.records) {
    if (const auto* laser = std::get_if<LaserRecord>(&record)) {
      // No raw record since the last scan: the odometry did not see this step (seattle turns
      // 80 degrees in such a gap), so there is none for it.
      if (log.counts.odom > 0) out.push_back(measured ? chained : std::nullopt);
      else out.push_back(laser->odom_pose);
      after = laser;
      measured = false;
      continue;
    }
    const SE2& pose = std::get<OdomRecord>(record).pose;
    const bool reset = resets && after != nullptr && SamePose(pose, after->laser_pose);
    if (!chained) {
      chained = pose;
    } else if (!reset) {
      chained = *chained * last_raw->Inverse() * pose;
    }
    measured = measured || !reset;
    last_raw = pose;
    after = nullptr;
  }
  return out;
}

TimeQuality ClassifyTimes(const std::vector<double>& stamps) {
  if (stamps.size() < 2) return TimeQuality::kUsable;
  if (std::all_of(stamps.begin(), stamps.end(), [](double t) { return t == 0.0; })) {
    return TimeQuality::kZero;
  }
  // 4e9 s after 1970 is in 2096: such stamps are an unsigned counter that wrapped below zero.
  if (std::any_of(stamps.begin(), stamps.end(), [](double t) { return std::abs(t) > 4e9; })) {
    return TimeQuality::kWrapped;
  }
  std::size_t equal = 0, backwards = 0;
  for (std::size_t i = 1; i < stamps.size(); ++i) {
    equal += stamps[i] == stamps[i - 1] ? 1 : 0;
    backwards += stamps[i] < stamps[i - 1] ? 1 : 0;
  }
  const std::size_t steps = stamps.size() - 1;
  if (equal * 2 >= steps) return TimeQuality::kConstant;
  if ((equal + backwards) * 10 > steps || stamps.back() <= stamps.front()) {
    return TimeQuality::kNotIncreasing;
  }
  return TimeQuality::kUsable;
}

CarmenProfile MeasureCarmenLog(const CarmenLog& log) {
  CarmenProfile p;
  const std::vector<const LaserRecord*> lasers = Lasers(log);
  p.scans = lasers.size();
  if (lasers.empty()) return p;
  p.beams = lasers.front()->scan.ranges_m.size();
  p.angle_increment_rad = lasers.front()->scan.angle_increment_rad;
  const auto odometry = ScanOdometry(log, &p.gmapping_resets);
  std::vector<double> steps, turns, stamps;
  for (std::size_t i = 0; i < lasers.size(); ++i) {
    stamps.push_back(lasers[i]->scan.timestamp_s);
    if (i == 0 || !odometry[i] || !odometry[i - 1]) continue;
    const SE2 d = geometry::Between(*odometry[i - 1], *odometry[i]);
    steps.push_back(d.translation().Norm());
    turns.push_back(std::abs(d.theta()));
  }
  p.odometry = log.counts.odom > 0 ? OdometrySource::kOdomRecords : OdometrySource::kLaserFields;
  p.median_step_m = Median(steps);
  p.median_turn_rad = Median(turns);
  double moved = 0.0;
  for (std::size_t i = 0; i < steps.size(); ++i) moved += steps[i] + turns[i];
  // (Raw logs write the same odometry pose into the laser pose and odom fields, so equal
  // fields do not tell a corrected pose apart; corrected logs carry ODOM records.)
  p.real_odometry = !steps.empty() && moved > 0.01;
  if (!p.real_odometry) p.odometry = OdometrySource::kNone;
  p.times = ClassifyTimes(stamps);
  if (p.times == TimeQuality::kUsable) p.duration_s = stamps.back() - stamps.front();
  std::vector<const scan::LaserScan*> scans;
  scans.reserve(lasers.size());
  for (const LaserRecord* l : lasers) scans.push_back(&l->scan);
  p.no_echo = scan::FindNoEchoPlaceholders(scans);
  return p;
}

std::string Describe(const CarmenProfile& p) {
  constexpr double kDeg = 180.0 / std::numbers::pi;
  char buf[512];
  const char* odom = p.odometry == OdometrySource::kOdomRecords
                         ? (p.gmapping_resets ? "ODOM records (GMapping resets skipped)"
                                              : "ODOM records")
                         : p.odometry == OdometrySource::kLaserFields ? "laser odom fields"
                                                                      : "none";
  std::string times = ToString(p.times);
  if (p.times == TimeQuality::kUsable) {
    std::snprintf(buf, sizeof buf, " (%.0f s)", p.duration_s);
    times += buf;
  } else {
    times += ", scan order used";
  }
  std::string echo = "no placeholders";
  if (p.no_echo.threshold_m) {
    std::snprintf(buf, sizeof buf, "no echo >= %.2f m (%zu readings)", *p.no_echo.threshold_m,
                  p.no_echo.readings);
    echo = buf;
  }
  std::snprintf(buf, sizeof buf,
                "%zu scans, %zu beams at %.2f deg, step %.2f m / %.1f deg, odometry: %s, "
                "times %s, %s",
                p.scans, p.beams, p.angle_increment_rad * kDeg, p.median_step_m,
                p.median_turn_rad * kDeg, odom, times.c_str(), echo.c_str());
  return buf;
}

}  // namespace manifold::io

// The station's edge check of one robot's readings (issue 13): every number a server sends is
// held against the robot's own CONF and GEO and against physical sense before the decoder turns
// it into scans, odometry or sightings, so that no reading can move a robot a million metres,
// mount its laser kilometres away or stall its clock. A reading that fails is refused (an Error
// the decoder returns; IsRejection() tells it from a malformed line), counted, and never reaches
// the SLAM, the graph or the grids. Checks:
//   - laser: FOV and Resolution sane, at most max_beams, a beam count within what FOV/Resolution
//     allow as printed (the server truncates both to a few decimals: `Resolution 0.0043` for a
//     0.25 degree laser gives 731 beams exactly, and 721 are right), every range finite and
//     within the scanner's MaxRange (CONF; -1, the UT2004 no-echo, is fine);
//   - CONF: 0 <= MinRange < MaxRange <= max_range_m; GEO: the laser within max_mount_offset_m;
//   - odometry: finite, and each step one a robot can drive in the time since the last one;
//   - sightings (RFID, victims): within max_sighting_m of the robot; start poses finite;
//   - time: each kind of reading monotonic; a forward jump above time_jump_s is reported (the
//     reading is kept; the mission's clock does not follow the jump, see sim_clock.h).
// A stream that keeps going in a new frame is followed after reanchor_after readings that agree
// with each other: a clock that went back (reported), or odometry that jumped (reported; later
// readings are moved back into the frame of the earlier ones, as if the robot had not moved
// during the jump). Commands (INIT, DRIVE, GET...) pass; INIT (a new spawn) resets odometry and
// time. Pure: no clock, no I/O.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>

#include "common/result.h"
#include "geometry/se2.h"
#include "usarsim/messages.h"

namespace manifold::station {

struct ReadingLimits {
  double max_speed_mps = 10.0;  // odometry: faster than any robot of the competition
  double max_turn_radps = 10.0;
  double odometry_slack_m = 0.5;  // added to speed * dt (rounding, the first step)
  double odometry_slack_rad = 0.5;
  double max_gap_s = 10.0;          // time counted at most this much in a step's bound
  double max_step_no_time_m = 2.0;  // between readings without Time
  double max_odometry_m = 1e5;      // odometry and start poses within this of the origin
  double max_mount_offset_m = 3.0;  // the laser's GEO from the robot's origin
  double max_range_m = 1000.0;      // CONF MaxRange; the range bound before any CONF
  double range_tolerance = 0.05;    // relative, above MaxRange (+ 0.05 m)
  double max_sighting_m = 50.0;     // RFID tags and victims relative to the robot
  std::size_t max_beams = 8192;
  int beam_count_slack = 2;   // beyond the count FOV and Resolution allow as printed
  double time_jump_s = 60.0;  // a forward jump above this is reported
  int reanchor_after = 10;    // agreeing readings in a new frame before it is followed
};

struct ValidationStats {
  std::size_t rejected = 0;        // readings refused
  std::size_t time_backwards = 0;  // of them, because their time went back
  std::size_t time_jumps = 0;      // forward jumps reported (the readings were kept)
  std::size_t reanchors = 0;       // new clocks or odometry frames followed
  std::string last_problem;        // the latest refusal, jump or re-anchoring, for a person
};

class ReadingValidator {
 public:
  explicit ReadingValidator(ReadingLimits limits = {});

  // Checks one message of the robot's stream (either direction) in stream order; an Error
  // (IsRejection) refuses it. The state moves on as if it was decoded.
  Status Admit(const usarsim::Message& message);
  // An odometry pose (REP-103, from usarsim::WireToWorldSE2) in the frame of the readings the
  // validator followed before a jump; the identity correction until one happens.
  geometry::SE2 CorrectOdometry(const geometry::SE2& odom_T_robot) const {
    return correction_ * odom_T_robot;
  }
  const ValidationStats& stats() const { return stats_; }
  const ReadingLimits& limits() const { return limits_; }

 private:
  enum Kind { kLaser, kOdometry, kRfid, kVictim, kKinds };
  Status Refuse(const std::string& what, const char* where);
  Status CheckTime(Kind kind, std::optional<double> time_s, const char* where);
  Status CheckLaser(const usarsim::RangeScannerReading& laser);
  Status CheckOdometry(const usarsim::OdometryReading& odometry);
  bool StepAllowed(const geometry::SE2& a, const geometry::SE2& b,
                   std::optional<double> dt_s) const;
  Status CheckConf(const usarsim::RangeScannerConf& conf);
  Status CheckGeo(const usarsim::SensorGeo& geo);
  void Reset();

  ReadingLimits limits_;
  ValidationStats stats_;
  std::optional<double> range_max_m_;  // from the CONF
  std::optional<double> last_time_s_[kKinds];
  double latest_time_s_ = -1e300;  // the latest time of any kind
  int backwards_run_ = 0;          // consecutive readings whose time went back
  std::optional<double> backwards_last_s_;
  // Odometry, in the corrected frame.
  geometry::SE2 correction_;
  std::optional<geometry::SE2> odom_;
  std::optional<double> odom_time_s_;
  // A run of refused odometry readings that agree with each other (a frame that jumped).
  std::optional<geometry::SE2> jump_first_raw_, jump_last_raw_;
  std::optional<double> jump_last_time_s_;
  int jump_run_ = 0;
};

// True for what only a client sends (INIT, DRIVE, SET, GETSTARTPOSES, GETCONF, GETGEO): such a
// line from a server is recorded but not decoded (a server's INIT would start a new track, its
// GETCONF would hold the robot's readings).
bool IsClientCommand(const usarsim::Message& message);

// The Time of a laser, odometry, RFID or victim reading, when it has one.
std::optional<double> ReadingTime(const usarsim::Message& message);

// True for the Error of a refused reading (not a malformed line).
bool IsRejection(const Error& error);

// The beam counts a laser's FOV and Resolution allow as printed: each may be off by one unit of
// its last printed decimal (deduced from the value, at most 9), and `slack` beams more.
std::pair<long long, long long> BeamCountRange(double fov_rad, double resolution_rad, int slack);

}  // namespace manifold::station

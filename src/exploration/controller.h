// Local control of a skid-steer robot along a waypoint path: pure pursuit (Coulter, "Implementation
// of the Pure Pursuit Path Tracking Algorithm", CMU-RI-TR-92-01, 1992) gives a desired (v, omega);
// a small dynamic-window style check (Fox, Burgard, Thrun, "The Dynamic Window Approach to
// Collision Avoidance", IEEE RAM 1997) scores a few candidate arcs against the latest laser
// points and keeps the closest safe one; a stuck detector triggers a back-up-and-turn recovery.
// Differential-drive kinematics: v = r (wl + wr) / 2, omega = r (wr - wl) / b; Left < Right turns
// left. Defaults are the USARSim P2AT (wheel radius 0.13 m, separation 0.4712 m, 5.385 rad/s).
#pragma once

#include <cstddef>
#include <deque>
#include <utility>
#include <vector>

#include "geometry/se2.h"
#include "scan/laser_scan.h"

namespace manifold::exploration {

struct ControllerOptions {
  double wheel_radius_m = 0.13;
  double wheel_separation_m = 0.4712;
  double max_wheel_speed_radps = 5.385;
  double max_speed_mps = 0.5;
  double max_turn_radps = 1.2;
  double lookahead_m = 0.6;
  double goal_tolerance_m = 0.25;
  double rotate_in_place_rad = 0.9;  // heading error above which the robot turns on the spot
  // Obstacle avoidance, clearances measured from the robot disc's edge.
  double robot_radius_m = 0.3;
  double safety_distance_m = 0.12;  // arcs coming closer than this are refused
  double slow_distance_m = 0.5;     // speed scales down with clearance below this
  double arc_horizon_s = 1.5;
  double min_arc_length_m = 0.4;
  int num_arcs = 11;
  double obstacle_range_m = 2.0;  // scan points farther than this are ignored
  // Stuck detection: motion commanded for stuck_window_s but less than stuck_progress_m moved.
  double stuck_window_s = 6.0;
  double stuck_progress_m = 0.2;
  double recovery_backup_s = 1.5;
  double recovery_backup_mps = 0.2;
  double recovery_turn_s = 1.5;
  double recovery_turn_radps = 1.0;
};

struct WheelCommand {
  double left_radps = 0.0;
  double right_radps = 0.0;
};
struct Velocity {
  double v_mps = 0.0;
  double omega_radps = 0.0;
};

// Wheel speeds for (v, omega), both scaled down together (same curvature) to the wheel limit.
WheelCommand ToWheelSpeeds(const Velocity& velocity, const ControllerOptions& options);
Velocity FromWheelSpeeds(const WheelCommand& wheels, const ControllerOptions& options);

// Pure pursuit towards `target_robot` (the lookahead point in the robot frame); slows down
// within slow_down_m of the path's end (distance_to_end_m).
Velocity PurePursuit(geometry::Point2 target_robot, double distance_to_end_m,
                     const ControllerOptions& options);

// Least clearance (distance from the robot disc's edge to the nearest point, robot frame) along
// the arc driven at `velocity` for the horizon (at least min_arc_length_m long); the current
// clearance for a turn on the spot.
double ArcClearanceM(const Velocity& velocity, const std::vector<geometry::Point2>& obstacles_robot,
                     const ControllerOptions& options);

struct AvoidanceResult {
  Velocity velocity;
  bool adjusted = false;  // the desired command was changed
  bool blocked = false;   // no safe arc: turning on the spot
};
// The safe candidate closest to `desired`: desired itself when safe, else another arc, else a
// turn on the spot towards the freer side.
AvoidanceResult AvoidObstacles(const Velocity& desired,
                               const std::vector<geometry::Point2>& obstacles_robot,
                               const ControllerOptions& options);

// Scan points in the robot frame within obstacle_range_m.
std::vector<geometry::Point2> ObstaclePoints(const scan::LaserScan& scan,
                                             const ControllerOptions& options);

class StuckDetector {
 public:
  StuckDetector(double window_s, double min_progress_m)
      : window_s_(window_s), min_progress_m_(min_progress_m) {}
  // True when motion has been commanded for the whole last window and the robot stayed within
  // min_progress_m of where it is now.
  bool Update(geometry::Point2 position, bool commanding_motion, double time_s);
  void Reset() { history_.clear(); }

 private:
  double window_s_;
  double min_progress_m_;
  std::deque<std::pair<double, geometry::Point2>> history_;
};

enum class FollowState { kIdle, kFollowing, kAvoiding, kBlocked, kRecovering, kArrived };
const char* ToString(FollowState state);

struct ControlOutput {
  WheelCommand wheels;
  Velocity velocity;
  FollowState state = FollowState::kIdle;
};

// Follows one waypoint path at a time; time comes in with each update.
class PathFollower {
 public:
  explicit PathFollower(const ControllerOptions& options = {});
  // A new path (world frame); an ongoing recovery finishes first.
  void SetPath(std::vector<geometry::Point2> waypoints_world);
  void Stop();
  // One control step; `scan` may be null (no avoidance then).
  ControlOutput Update(const geometry::SE2& world_T_robot, const scan::LaserScan* scan,
                       double time_s);

  FollowState state() const { return state_; }
  int recoveries() const { return recoveries_; }
  const std::vector<geometry::Point2>& path() const { return path_; }

 private:
  ControlOutput Recover(double time_s);
  // Lookahead point (world) and remaining distance along the path from the robot's position.
  std::pair<geometry::Point2, double> Lookahead(geometry::Point2 position);

  ControllerOptions options_;
  std::vector<geometry::Point2> path_;
  std::size_t segment_ = 0;
  StuckDetector stuck_;
  FollowState state_ = FollowState::kIdle;
  double recovery_start_s_ = 0.0;
  double recovery_turn_sign_ = 1.0;
  bool recovering_ = false;
  int recoveries_ = 0;
};

}  // namespace manifold::exploration

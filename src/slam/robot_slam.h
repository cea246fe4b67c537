// The per-robot pipeline of Pfingsthorn, Slamet, Visser, "A Scalable Hybrid Multi-Robot SLAM
// Method for Highly Detailed Maps" (RoboCup 2007), on the shared manifold graph:
//  1. match each new scan against the scan of the current node with the Weighted Scan
//     Matcher (the only motion source; a motion prior only seeds the match);
//  2. keep the estimate node_T_robot while the match stays certain;
//  3. when the uncertainty or the overlap crosses a threshold, or the robot has moved far
//     enough, add a node holding the scan and a link {node, new, delta, Sigma};
//  4. before adding a node, look for an existing node of the robot's component near the
//     robot and continue from it when the scans match (re-localisation on the manifold);
//  5. when matching fails beyond recovery, start a new component (lost track).
// Single-threaded and synchronous: one RobotSlam per robot; the Graph is shared.
#pragma once

#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "common/ids.h"
#include "geometry/se2.h"
#include "graph/graph.h"
#include "matching/correlative_matcher.h"
#include "matching/weighted_scan_matcher.h"
#include "scan/laser_scan.h"

namespace manifold::slam {

enum class MotionPrior {
  kNone,              // the paper's way: the last estimate seeds the match
  kConstantVelocity,  // the last displacement repeated
  kOdometry,          // the odometry increment since the last scan
};

struct SlamOptions {
  MotionPrior motion_prior = MotionPrior::kConstantVelocity;
  matching::WeightedScanMatcherOptions matcher;
  // When WSM fails, a correlative search around the prediction seeds it again (after a jump
  // or a fast turn that leaves the prediction outside WSM's basin).
  bool correlative_fallback = true;
  double correlative_window_m = 0.6;
  double correlative_window_rad = 0.7;
  // A new node is made when any of these is crossed by the match against the current node.
  double new_node_distance_m = 0.5;
  double new_node_rotation_rad = 0.35;
  double new_node_max_sigma_m = 0.05;       // sqrt of the largest translational eigenvalue
  double new_node_max_sigma_rad = 0.02;
  double new_node_min_overlap_ratio = 0.6;
  // Re-localisation: existing nodes of the own component within this distance of the robot
  // are tried, nearest first, before a new node is made.
  bool relocalize = true;
  double reloc_radius_m = 0.6;
  int reloc_max_candidates = 3;
  double reloc_min_overlap_ratio = 0.6;
  // Nodes made more than this many nodes ago are "old": the robot drifted since, so they
  // are searched farther (reloc_old_radius_m) and with the correlative search around the guess.
  int reloc_old_node_gap = 30;
  double reloc_old_radius_m = 2.0;
  double reloc_old_window_m = 1.2;
  double reloc_old_window_rad = 0.25;
  // An old node that failed to match is not tried again for this many new nodes.
  int reloc_retry_after_nodes = 10;
  // Along a direction the match cannot observe (WSM's degenerate direction, e.g. along a
  // featureless corridor), keep the prediction instead of the matcher's estimate there. Worth
  // it when the prediction is informed (odometry); the live missions turn it on. The variance
  // widened along that direction then does not count towards new_node_max_sigma_m either.
  bool degenerate_keeps_prediction = false;
  // Consecutive failed matches after which the robot is lost: a new component starts.
  int lost_after_failures = 8;
  // With the odometry prior and odometry at hand, a robot whose scan does not match is not
  // lost: the scan (when it has enough points to anchor matches) becomes a node linked by the
  // odometry increment, with a covariance that grows with the motion
  // (sigma = floor + per-metre * distance + per-radian * |turn|). The component stays whole
  // and loop closing can later tie the bridged stretch back to the map.
  bool odometry_bridges_failures = false;
  double odometry_sigma_floor_m = 0.02;
  double odometry_sigma_per_m = 0.1;
  double odometry_sigma_floor_rad = 0.01;
  double odometry_sigma_rad_per_rad = 0.1;
  double odometry_sigma_rad_per_m = 0.05;
  // With the odometry prior: a match that lands farther than this from the odometry's
  // prediction (translation, rotation; 0 = no gate) is not believed and the scan counts as
  // failed. For robots whose odometry is good between two scans (the simulator's): a scan slid
  // 0.8 m along a corridor during a turn on the spot was once accepted. Off for logs, whose raw
  // odometry between keyframes is off by degrees (Intel: median 2.5 deg).
  double odometry_gate_m = 0.0;
  double odometry_gate_rad = 0.0;
  // With the odometry prior: a match that never settled (WSM's last steps still moving when its
  // iterations ran out, which it accepts when they are small) is refused too. Seen live: a
  // nearly degenerate match crept 0.26 m along its weak direction in 30 steps of < 2 cm.
  bool odometry_gate_unsettled = false;
};

// What one scan did.
enum class ScanEvent {
  kFirstNode,     // the robot's first node (or first after being lost): a new component
  kTracked,       // matched against the current node, estimate kept
  kNewNode,       // a node and a link were added
  kRelocalized,   // continued from an existing node
  kMatchFailed,   // no trustworthy match: the estimate is the prediction
  kBridged,       // no match, but odometry carried the robot to a new node (linked by it)
  kLost,          // too many failures: a new component was started
};
const char* ToString(ScanEvent event);

// The pose of one input scan, relative to a node, so a refitted graph moves it too.
struct TrajectoryEntry {
  double timestamp_s = 0.0;
  NodeId node;
  geometry::SE2 node_T_robot;
};

struct SlamStats {
  std::size_t scans = 0, nodes = 0, links = 0, relocalizations = 0, failures = 0, lost = 0;
  std::size_t fallbacks = 0;  // matches rescued by the correlative search
  std::size_t reloc_searches = 0;  // correlative searches against old nodes
  std::size_t bridges = 0;         // nodes linked by odometry alone (odometry_bridges_failures)
  std::size_t odometry_rejections = 0;  // matches refused by the odometry gate

  // Sums another track's counts into these (a robot's tracks, a replay's robots).
  SlamStats& operator+=(const SlamStats& other);
};

class RobotSlam {
 public:
  RobotSlam(RobotId robot, graph::Graph* graph, const SlamOptions& options,
            const geometry::SE2& world_T_start = {});

  // Processes one scan. odom_T_robot is the odometry pose at the scan time, when the log or
  // robot has one (used only with MotionPrior::kOdometry).
  ScanEvent AddScan(std::shared_ptr<const scan::LaserScan> scan,
                    const std::optional<geometry::SE2>& odom_T_robot = std::nullopt);

  // The current estimate in the world frame (at the current node's current pose).
  geometry::SE2 world_T_robot() const;
  // After the graph's poses were refitted (online loop closing): continue from the current
  // node's new pose in `refitted` (a snapshot of this SLAM's graph).
  void Resync(const graph::GraphData& refitted);
  std::optional<NodeId> current_node() const { return current_; }
  // The estimate relative to the current node (identity before the first scan).
  const geometry::SE2& node_T_robot() const { return node_T_robot_; }
  const std::vector<TrajectoryEntry>& trajectory() const { return trajectory_; }
  const SlamStats& stats() const { return stats_; }
  RobotId robot() const { return robot_; }

 private:
  geometry::SE2 Predict(const std::optional<geometry::SE2>& odom) const;
  bool NeedsNewNode(const matching::MatchResult& m) const;
  matching::MatchResult MatchCurrent(const matching::PreparedScan& scan, geometry::SE2* guess);
  // WSM from `guess`, keeping the guess along a degenerate direction when so configured.
  matching::MatchResult MatchWithPrior(const matching::PreparedScan& reference,
                                       const matching::PreparedScan& current,
                                       const geometry::SE2& guess);
  ScanEvent Track(std::shared_ptr<const scan::LaserScan> scan, matching::PreparedScan prepared,
                  const matching::MatchResult& m);
  const matching::PreparedScan& PreparedOf(NodeId id);
  ScanEvent StartComponent(std::shared_ptr<const scan::LaserScan> scan, const geometry::SE2& world_T_robot,
                           ScanEvent event);
  bool TryRelocalize(const matching::PreparedScan& current, const geometry::SE2& world_T_robot,
                     const matching::MatchResult& from_current);
  ScanEvent AddNodeHere(std::shared_ptr<const scan::LaserScan> scan, matching::PreparedScan prepared,
                        const matching::MatchResult& m);
  // The odometry gate: m lands too far from the odometry's prediction, or never settled.
  bool OdometryRefuses(const matching::MatchResult& m, const geometry::SE2& prediction) const;
  // Covariance of an odometry-only link over the displacement d.
  Eigen::Matrix3d OdometryCovariance(const geometry::SE2& d) const;
  void Record(double timestamp_s);

  RobotId robot_;
  graph::Graph* graph_;
  SlamOptions options_;
  matching::WeightedScanMatcher matcher_;
  matching::CorrelativeMatcher fallback_;
  matching::CorrelativeMatcher reloc_search_;
  geometry::SE2 world_T_start_;

  std::optional<NodeId> current_;
  geometry::SE2 world_T_current_;  // the current node's pose when it became current
  geometry::SE2 node_T_robot_;     // the estimate, relative to the current node
  geometry::SE2 last_motion_;      // robot displacement between the last two scans
  std::optional<geometry::SE2> last_odom_;
  int failures_ = 0;
  // The last scan tracked against the current node, kept so that a failed match can fall back
  // to it: it becomes a node and the failed scan is matched again against it.
  struct LastGood {
    std::shared_ptr<const scan::LaserScan> scan;
    matching::PreparedScan prepared;
    matching::MatchResult match;
  };
  std::optional<LastGood> last_good_;
  std::unordered_map<NodeId, matching::PreparedScan> prepared_;  // own nodes' match models
  std::unordered_map<NodeId, std::uint32_t> reloc_failed_at_;  // old node -> current index then
  std::vector<TrajectoryEntry> trajectory_;
  SlamStats stats_;
};

// World poses of a trajectory at the nodes' poses in `data` (after any refit).
std::vector<std::pair<double, geometry::SE2>> WorldTrajectory(
    const std::vector<TrajectoryEntry>& trajectory, const graph::GraphData& data);

}  // namespace manifold::slam

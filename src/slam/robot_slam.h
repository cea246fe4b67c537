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

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "common/ids.h"
#include "geometry/se2.h"
#include "graph/graph.h"
#include "matching/correlative_matcher.h"
#include "matching/local_map.h"
#include "matching/weighted_scan_matcher.h"
#include "scan/laser_scan.h"
#include "slam/scan_to_map.h"
#include "slam/step_prior.h"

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
  // widened along that direction then does not count towards new_node_max_sigma_m either, and
  // the links made of such matches (new nodes, relocalisations) carry the prediction's variance
  // there: a corridor's chain is as stiff as the odometry, so a closure aliased along the
  // corridor cannot slide it. The price: where the odometry slips (a robot pushing against an
  // obstacle) the chain keeps that error too.
  bool degenerate_keeps_prediction = false;
  // With it, a tracking match within this many decades above degenerate_eigen_ratio moves from
  // the prediction along its weakest direction only in part (ShrinkTowardsPriorAlongWeakest):
  // no knife-edge between a kept and a believed direction. 0: off.
  double near_degenerate_decades = 1.0;
  // Consecutive failed matches after which the robot is lost: a new component starts.
  int lost_after_failures = 8;
  // With the odometry prior and odometry at hand, a robot whose scan does not match is not
  // lost: the scan (when it has enough points to anchor matches) becomes a node linked by the
  // odometry increment, with a covariance that grows with the motion
  // (sigma = floor + per-metre * distance + per-radian * |turn|). The component stays whole
  // and loop closing can later tie the bridged stretch back to the map.
  // Only a scan that could not be matched, and that the odometry puts out of the current
  // node's reach (beyond twice new_node_distance_m from it), is bridged:
  // - nearer, the next scan may match the node again. A turn on the spot is no reason: the
  //   search covers any heading, and robots turning in a crowded start bridged scans of few
  //   points that later misled them;
  // - a match a gate refused says the scans agree with each other, not with the odometry,
  //   whose step is then what is in doubt. MIT CSAIL's odometry stalls while the robot drives
  //   on: bridging every failed scan took its relations error from 0.049 to 1.27 m, sparing
  //   only the refused ones to 0.77 m; with both rules no scan is bridged there.
  // Keyframe logs at 2 m steps (every other scan of the public logs) need it: without, a failed
  // match leaves the robot metres from its node, the next scans fail too, and the track is
  // lost or taken by a wrong match (intel 8.2 m, acapulco 2.0 m aligned ATE).
  // The same figures are the odometry prior's uncertainty (step_prior.h); they cover the
  // odometry of the public keyframe logs (GMapping's ODOM records against its corrected poses:
  // at most 1-4 steps in 1000 of intel, aces, acapulco, fhw, seattle, csail beyond the prior
  // gate) and of the simulator.
  bool odometry_bridges_failures = true;
  double odometry_sigma_floor_m = 0.03;
  double odometry_sigma_per_m = 0.1;
  double odometry_sigma_m_per_rad = 0.15;
  double odometry_sigma_floor_rad = 0.02;
  double odometry_sigma_rad_per_rad = 0.15;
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
  // The prior of each step (step_prior.h): with odometry the odometry_sigma_* model of the
  // odometry's step; without (constant velocity, none) this one, of the last displacement.
  StepNoise motion_noise{0.05, 0.5, 0.03, 0.5, 0.1};
  // The sanity test of every accepted match (tracking, the retry from the last good scan,
  // scan-to-map, relocalisation): it lands within this squared Mahalanobis distance of the prior
  // given both uncertainties (chi-square, 3 dof, 0.999: 16.3); 0 = no test.
  double prior_gate_chi2 = 16.3;
  // The prior's noise is scaled by what the log shows (step_prior.h, NoiseScale): the running
  // means of the matches' errors from the nominal prior, at this rate per match (0 = fixed);
  // the gate keeps the model at least, the search may shrink to min_noise_factor of it.
  double prior_noise_rate = 0.05;
  double min_noise_factor = 0.05;
  // Scan-to-map matching (scan_to_map.h): when the prior's search window (its learnt
  // uncertainty) exceeds these, beyond the basin of a match from the prior, or the match
  // against the current node fails or disagrees with the prior, the scan is matched against the
  // local map of the robot's last local_map_nodes nodes within local_map_radius_m, seeded by a
  // branch-and-bound search over the prior's window.
  bool scan_to_map = true;
  double scan_to_map_step_m = 0.3;
  double scan_to_map_step_rad = 0.2;
  int local_map_nodes = 8;
  double local_map_radius_m = 15.0;
  ScanToMapOptions scan_to_map_options;
  // A new node's link is refined against the same local map (from the match against the current
  // node), and kept when it moves the match by less than these.
  double refine_max_shift_m = 0.1;
  double refine_max_shift_rad = 0.035;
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
  kRefused,       // the graph refused the scan's node (a non-finite pose or link): the scan is
                  // left out, the estimate kept; RobotSlam::last_error() says why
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
  std::size_t prior_rejections = 0;     // matches refused by the prior's sanity test
  std::size_t map_searches = 0;         // scan-to-map searches, and how many gave the match
  std::size_t map_matches = 0;
  std::size_t refused = 0;              // nodes the graph refused (ScanEvent::kRefused)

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
  // Why the graph last refused a node ("" if it never did).
  const std::string& last_error() const { return last_error_; }
  RobotId robot() const { return robot_; }

 private:
  geometry::SE2 Predict(const std::optional<geometry::SE2>& odom) const;
  // node_T_robot by the odometry, when it read something new for this scan.
  std::optional<geometry::SE2> OdometryPrediction(const std::optional<geometry::SE2>& odom) const;
  StepPrior MakePrior(const std::optional<geometry::SE2>& odom) const;
  bool Agrees(const StepPrior& prior, const matching::MatchResult& m) const;
  bool NeedsNewNode(const matching::MatchResult& m) const;
  matching::MatchResult MatchCurrent(const matching::PreparedScan& scan, StepPrior* prior);
  matching::MatchResult MatchNode(const matching::PreparedScan& scan, StepPrior* prior);
  // The current node first, then the recent nodes within reach, in the current node's frame.
  std::vector<MapNode> LocalMapNodes();
  // The map of LocalMapNodes(), built once for as long as the nodes and their poses stay the
  // same: the scans tracked on one node, and that node's successor's refinement, share it.
  const matching::LocalMap& LocalMapOfRecentNodes(const std::vector<MapNode>& nodes);
  matching::MatchResult RefinedOnLocalMap(const matching::PreparedScan& prepared,
                                          const matching::MatchResult& m);
  void Visit(NodeId node);
  // WSM from `guess`, keeping the guess along a degenerate direction when so configured.
  matching::MatchResult MatchWithPrior(const matching::PreparedScan& reference,
                                       const matching::PreparedScan& current,
                                       const geometry::SE2& guess);
  // With degenerate_keeps_prediction, a degenerate match takes `guess` along its weak
  // direction (KeepPriorAlongWeakDirection); says whether it did. (A nearly degenerate one is
  // moved part of the way in MatchWithPrior, tracking only.)
  bool KeepPrediction(matching::MatchResult& m, const geometry::SE2& guess) const;
  ScanEvent Track(std::shared_ptr<const scan::LaserScan> scan, matching::PreparedScan prepared,
                  const matching::MatchResult& m);
  const matching::PreparedScan& PreparedOf(NodeId id);
  // Counts a node the graph refused and keeps why; returns kRefused.
  ScanEvent Refused(const Error& error);
  ScanEvent StartComponent(std::shared_ptr<const scan::LaserScan> scan, const geometry::SE2& world_T_robot,
                           ScanEvent event);
  bool TryRelocalize(const matching::PreparedScan& current, const geometry::SE2& world_T_robot,
                     const matching::MatchResult& tracked);
  // The sanity test of a relocalisation onto `node`: m (node_T_robot) against the tracked
  // estimate, given the uncertainty of the path between the current node and `node`.
  bool RelocalizationAgrees(const graph::GraphData& snapshot, const graph::Node& node,
                            const matching::MatchResult& m,
                            const matching::MatchResult& from_current) const;
  ScanEvent AddNodeHere(std::shared_ptr<const scan::LaserScan> scan, matching::PreparedScan prepared,
                        matching::MatchResult m);
  // With degenerate_keeps_prediction, m's variance along its weak direction is the motion
  // prior's over m's displacement (PriorCovarianceAlongWeakDirection).
  void KeptPriorCovariance(matching::MatchResult& m) const;
  // The odometry gate: m lands too far from the odometry's prediction, or never settled.
  bool OdometryRefuses(const matching::MatchResult& m, const geometry::SE2& prediction) const;
  // Covariance of an odometry-only link over the displacement d.
  Eigen::Matrix3d OdometryCovariance(const geometry::SE2& d) const;
  void Record(double timestamp_s);

  RobotId robot_;
  graph::Graph* graph_;
  SlamOptions options_;
  matching::WeightedScanMatcher matcher_;
  matching::WeightedScanMatcher map_matcher_;  // scan-to-map: with point-to-point pairs
  matching::CorrelativeMatcher fallback_;
  matching::CorrelativeMatcher reloc_search_;
  geometry::SE2 world_T_start_;

  std::optional<NodeId> current_;
  geometry::SE2 world_T_current_;  // the current node's pose when it became current
  geometry::SE2 node_T_robot_;     // the estimate, relative to the current node
  geometry::SE2 last_motion_;      // robot displacement between the last two scans
  std::optional<geometry::SE2> last_odom_;
  // The odometry at the last scan where it was read afresh, with the estimate then (relative to
  // a node, so refits move it too). An odometry that repeats its reading while the robot moves
  // (frozen, then catching up at once: MIT CSAIL) tells nothing of the steps it missed; when it
  // moves again, its increment since the anchor is what it measured.
  struct OdometryAnchor {
    NodeId node;
    geometry::SE2 node_T_robot;
    geometry::SE2 odom;
  };
  std::optional<OdometryAnchor> anchor_;
  int failures_ = 0;
  // The prior's covariance of the steps since the last accepted match (the robot is where the
  // prior put it, no better): the next prior is as uncertain as all of them together.
  Eigen::Matrix3d pending_covariance_ = Eigen::Matrix3d::Zero();
  NoiseScale noise_scale_;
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
  std::deque<NodeId> recent_;  // nodes the robot was last at, newest first (the local map)
  // The last local map built and what it was built from (prepared_ never drops a node, so a
  // scan's address names its node for the robot's lifetime).
  std::vector<MapNode> local_map_nodes_;
  std::optional<matching::LocalMap> local_map_;
  std::vector<TrajectoryEntry> trajectory_;
  SlamStats stats_;
  std::string last_error_;
};

// World poses of a trajectory at the nodes' poses in `data` (after any refit).
std::vector<std::pair<double, geometry::SE2>> WorldTrajectory(
    const std::vector<TrajectoryEntry>& trajectory, const graph::GraphData& data);

}  // namespace manifold::slam

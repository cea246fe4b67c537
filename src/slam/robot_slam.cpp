#include "slam/robot_slam.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "geometry/covariance.h"

namespace manifold::slam {

SlamStats& SlamStats::operator+=(const SlamStats& o) {
  scans += o.scans;
  nodes += o.nodes;
  links += o.links;
  relocalizations += o.relocalizations;
  failures += o.failures;
  lost += o.lost;
  fallbacks += o.fallbacks;
  reloc_searches += o.reloc_searches;
  bridges += o.bridges;
  odometry_rejections += o.odometry_rejections;
  return *this;
}

using geometry::SE2;

const char* ToString(ScanEvent e) {
  switch (e) {
    case ScanEvent::kFirstNode: return "first_node";
    case ScanEvent::kTracked: return "tracked";
    case ScanEvent::kNewNode: return "new_node";
    case ScanEvent::kRelocalized: return "relocalized";
    case ScanEvent::kMatchFailed: return "match_failed";
    case ScanEvent::kBridged: return "bridged";
    case ScanEvent::kLost: return "lost";
  }
  return "?";
}

namespace {

matching::CorrelativeMatcherOptions CorrelativeOptions(
    const matching::WeightedScanMatcherOptions& refine, double window_m, double window_rad) {
  matching::CorrelativeMatcherOptions c;
  c.refine = refine;
  c.linear_window_m = window_m;
  c.angular_window_rad = window_rad;
  return c;
}

}  // namespace

RobotSlam::RobotSlam(RobotId robot, graph::Graph* graph, const SlamOptions& options,
                     const SE2& world_T_start)
    : robot_(robot), graph_(graph), options_(options), matcher_(options.matcher),
      fallback_(CorrelativeOptions(options.matcher, options.correlative_window_m,
                                   options.correlative_window_rad)),
      reloc_search_(CorrelativeOptions(options.matcher, options.reloc_old_window_m,
                                       options.reloc_old_window_rad)),
      world_T_start_(world_T_start) {}

SE2 RobotSlam::world_T_robot() const { return world_T_current_ * node_T_robot_; }

void RobotSlam::Resync(const graph::GraphData& refitted) {
  if (!current_) return;
  if (const graph::Node* n = refitted.FindNode(*current_)) world_T_current_ = n->world_T_node;
}

SE2 RobotSlam::Predict(const std::optional<SE2>& odom) const {
  switch (options_.motion_prior) {
    case MotionPrior::kNone: return node_T_robot_;
    case MotionPrior::kConstantVelocity: return node_T_robot_ * last_motion_;
    case MotionPrior::kOdometry:
      if (odom && last_odom_) return node_T_robot_ * Between(*last_odom_, *odom);
      return node_T_robot_;
  }
  return node_T_robot_;
}

// Step 3's test: has the match against the current node grown too uncertain, too far, or too
// weakly overlapping to keep extending it?
bool RobotSlam::NeedsNewNode(const matching::MatchResult& m) const {
  const SE2& d = m.reference_T_current;
  if (d.translation().Norm() > options_.new_node_distance_m) return true;
  if (std::abs(d.theta()) > options_.new_node_rotation_rad) return true;
  if (m.quality.overlap_ratio < options_.new_node_min_overlap_ratio) return true;
  const Eigen::Matrix2d cov_xy = m.covariance.topLeftCorner<2, 2>();
  // Along a weak translation the prediction stands (MatchWithPrior): the variance widened there
  // is not the match's uncertainty, only the one across it. Else every scan along a corridor, or
  // in a turn facing one long wall, would become a node, linked by a weaker match.
  const Eigen::Vector2d weak = m.quality.degenerate_direction.head<2>();
  const bool prediction_along_weak =
      m.degenerate() && options_.degenerate_keeps_prediction && weak.norm() >= 0.5;
  double var_xy = 0.0;
  if (prediction_along_weak) {
    const Eigen::Vector2d across = Eigen::Vector2d(-weak.y(), weak.x()).normalized();
    var_xy = across.dot(cov_xy * across);
  } else {
    var_xy = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(cov_xy).eigenvalues().maxCoeff();
  }
  if (std::sqrt(var_xy) > options_.new_node_max_sigma_m) return true;
  return std::sqrt(m.covariance(2, 2)) > options_.new_node_max_sigma_rad;
}

const matching::PreparedScan& RobotSlam::PreparedOf(NodeId id) {
  return prepared_.at(id);
}

void RobotSlam::Record(double timestamp_s) {
  trajectory_.push_back({timestamp_s, *current_, node_T_robot_});
}

ScanEvent RobotSlam::StartComponent(std::shared_ptr<const scan::LaserScan> scan,
                                    const SE2& world_T_robot, ScanEvent event) {
  graph::NewNode n{robot_, scan->timestamp_s, world_T_robot, scan, std::nullopt};
  auto id = graph_->AddNode(n);
  assert(id.ok());  // a node without component cannot be refused
  prepared_.emplace(*id, matcher_.Prepare(*scan));
  current_ = *id;
  world_T_current_ = world_T_robot;
  node_T_robot_ = SE2();
  failures_ = 0;
  ++stats_.nodes;
  if (event == ScanEvent::kLost) ++stats_.lost;
  return event;
}

ScanEvent RobotSlam::AddNodeHere(std::shared_ptr<const scan::LaserScan> scan,
                                 matching::PreparedScan prepared, const matching::MatchResult& m) {
  const SE2 world_T_node = world_T_current_ * m.reference_T_current;
  graph::NewNode n{robot_, scan->timestamp_s, world_T_node, scan, std::nullopt};
  auto id = graph_->AddLinkedNode(n, *current_, m.reference_T_current, m.covariance);
  assert(id.ok());  // the current node exists: the graph cannot refuse it
  prepared_.emplace(*id, std::move(prepared));
  current_ = *id;
  world_T_current_ = world_T_node;
  node_T_robot_ = SE2();
  ++stats_.nodes;
  ++stats_.links;
  return ScanEvent::kNewNode;
}

bool RobotSlam::OdometryRefuses(const matching::MatchResult& m, const SE2& prediction) const {
  const SE2 d = Between(prediction, m.reference_T_current);
  return (options_.odometry_gate_m > 0.0 && d.translation().Norm() > options_.odometry_gate_m) ||
         (options_.odometry_gate_rad > 0.0 && std::abs(d.theta()) > options_.odometry_gate_rad) ||
         (options_.odometry_gate_unsettled && !m.quality.converged);
}

Eigen::Matrix3d RobotSlam::OdometryCovariance(const SE2& d) const {
  const double dist = d.translation().Norm(), turn = std::abs(d.theta());
  const double s_t = options_.odometry_sigma_floor_m + options_.odometry_sigma_per_m * dist;
  const double s_r = options_.odometry_sigma_floor_rad + options_.odometry_sigma_rad_per_rad * turn +
                     options_.odometry_sigma_rad_per_m * dist;
  return Eigen::Vector3d(s_t * s_t, s_t * s_t, s_r * s_r).asDiagonal();
}

// Step 4: continue from an existing node of the own component when the robot is back near it.
bool RobotSlam::TryRelocalize(const matching::PreparedScan& current, const SE2& world_T_robot,
                              const matching::MatchResult& from_current) {
  if (!options_.relocalize) return false;
  const auto snapshot = graph_->Snapshot();
  const graph::Node* here = snapshot->FindNode(*current_);
  if (here == nullptr) return false;
  // Eligible nodes, best first by pose distance (position + heading at 1 m per rad): a node
  // facing elsewhere cannot be continued from, however close it is.
  struct Candidate {
    const graph::Node* node;
    double score;
    bool old;
  };
  std::vector<Candidate> eligible;
  for (const graph::Node* c : snapshot->NearestNodes(
           here->component, world_T_robot.translation(),
           std::max(options_.reloc_radius_m, options_.reloc_old_radius_m), 64)) {
    if (c->id == *current_ || c->id.robot != robot_) continue;
    const bool old = c->id.index + options_.reloc_old_node_gap < current_->index;
    const double distance = (c->world_T_node.translation() - world_T_robot.translation()).Norm();
    const double turn = std::abs(geometry::AngleDiff(c->world_T_node.theta(), world_T_robot.theta()));
    if (distance > (old ? options_.reloc_old_radius_m : options_.reloc_radius_m)) continue;
    if (turn > options_.new_node_rotation_rad) continue;
    if (old) {
      auto failed = reloc_failed_at_.find(c->id);
      if (failed != reloc_failed_at_.end() &&
          current_->index < failed->second + options_.reloc_retry_after_nodes) {
        continue;
      }
    }
    eligible.push_back({c, distance + turn, old});
  }
  std::stable_sort(eligible.begin(), eligible.end(),
                   [](const Candidate& a, const Candidate& b) { return a.score < b.score; });
  if (eligible.size() > static_cast<std::size_t>(options_.reloc_max_candidates)) {
    eligible.resize(static_cast<std::size_t>(options_.reloc_max_candidates));
  }
  for (const auto& [c, score, old] : eligible) {
    const SE2 guess = Between(c->world_T_node, world_T_robot);
    if (old) ++stats_.reloc_searches;
    const matching::MatchResult m = old ? reloc_search_.Match(PreparedOf(c->id), current, guess)
                                        : matcher_.Match(PreparedOf(c->id), current, guess);
    if (!m.ok() || m.quality.overlap_ratio < options_.reloc_min_overlap_ratio || NeedsNewNode(m)) {
      if (old) reloc_failed_at_[c->id] = current_->index;
      continue;
    }
    // Link current -> candidate through the robot: current_T_robot * (cand_T_robot)^-1.
    const SE2 robot_T_cand = m.reference_T_current.Inverse();
    const Eigen::Matrix3d cov = geometry::ComposeCovariance(
        from_current.reference_T_current, from_current.covariance, robot_T_cand,
        geometry::InverseCovariance(m.reference_T_current, m.covariance));
    graph::Link link{*current_, c->id, from_current.reference_T_current * robot_T_cand, cov,
                     graph::LinkKind::kReloc};
    if (!graph_->AddLink(link)) continue;
    current_ = c->id;
    world_T_current_ = c->world_T_node;
    node_T_robot_ = m.reference_T_current;
    ++stats_.links;
    ++stats_.relocalizations;
    return true;
  }
  return false;
}

// Step 1: the scan against the current node; on failure, the last good scan becomes a node
// and is tried instead, then the correlative search seeds WSM. *guess follows the node.
// Replaces the component of (estimate - guess) along the match's degenerate direction (over
// x, y, L*theta) by zero: the prediction stands where the scans say nothing.
static void KeepPredictionAlongWeakDirection(matching::MatchResult& m, const SE2& guess, double scale_m) {
  const Eigen::Vector3d d = m.quality.degenerate_direction;
  const SE2& e = m.reference_T_current;
  Eigen::Vector3d delta(e.x() - guess.x(), e.y() - guess.y(),
                        scale_m * geometry::AngleDiff(e.theta(), guess.theta()));
  delta -= delta.dot(d) * d;
  m.reference_T_current =
      SE2(guess.x() + delta.x(), guess.y() + delta.y(), guess.theta() + delta.z() / scale_m);
}

matching::MatchResult RobotSlam::MatchCurrent(const matching::PreparedScan& prepared, SE2* guess) {
  matching::MatchResult m = MatchWithPrior(PreparedOf(*current_), prepared, *guess);
  if (!m.ok() && last_good_) {
    // The scan may have moved out of the node's reach: the last good scan becomes a node and
    // the match is tried again from there.
    LastGood good = std::move(*last_good_);
    last_good_.reset();
    AddNodeHere(good.scan, std::move(good.prepared), good.match);
    *guess = Between(good.match.reference_T_current, *guess);
    m = MatchWithPrior(PreparedOf(*current_), prepared, *guess);
  }
  if (!m.ok() && options_.correlative_fallback) {
    m = fallback_.Match(PreparedOf(*current_), prepared, *guess);
    if (m.ok()) ++stats_.fallbacks;
  }
  return m;
}

matching::MatchResult RobotSlam::MatchWithPrior(const matching::PreparedScan& reference,
                                                const matching::PreparedScan& current,
                                                const SE2& guess) {
  matching::MatchResult m = matcher_.Match(reference, current, guess);
  if (m.ok() && m.degenerate() && options_.degenerate_keeps_prediction) {
    KeepPredictionAlongWeakDirection(m, guess, options_.matcher.rotation_scale_m);
  }
  return m;
}

// Steps 2-4 for a successful match against the current node.
ScanEvent RobotSlam::Track(std::shared_ptr<const scan::LaserScan> scan,
                           matching::PreparedScan prepared, const matching::MatchResult& m) {
  failures_ = 0;
  node_T_robot_ = m.reference_T_current;
  if (!NeedsNewNode(m)) {
    last_good_ = LastGood{std::move(scan), std::move(prepared), m};
    return ScanEvent::kTracked;
  }
  last_good_.reset();
  if (TryRelocalize(prepared, world_T_robot(), m)) return ScanEvent::kRelocalized;
  return AddNodeHere(std::move(scan), std::move(prepared), m);
}

ScanEvent RobotSlam::AddScan(std::shared_ptr<const scan::LaserScan> scan,
                             const std::optional<SE2>& odom) {
  ++stats_.scans;
  ScanEvent event;
  if (!current_) {
    event = StartComponent(scan, world_T_start_, ScanEvent::kFirstNode);
  } else {
    const SE2 before = world_T_robot();
    SE2 guess = Predict(odom);
    matching::PreparedScan prepared = matcher_.Prepare(*scan);
    matching::MatchResult m = MatchCurrent(prepared, &guess);
    const bool with_odometry = options_.motion_prior == MotionPrior::kOdometry && odom && last_odom_;
    if (m.ok() && with_odometry && OdometryRefuses(m, guess)) {
      m.status = matching::MatchStatus::kDiverged;  // the odometry stands against the match
      ++stats_.odometry_rejections;
    }
    if (m.ok()) {
      event = Track(scan, std::move(prepared), m);
    } else {
      ++stats_.failures;
      node_T_robot_ = guess;
      event = ScanEvent::kMatchFailed;
      // A scan with enough points can anchor a node: bridged by the odometry when so configured,
      // else, after lost_after_failures, a new component from the dead-reckoned pose (lost). A
      // blind scan anchors nothing: the robot stays on its node until one arrives.
      const bool anchors =
          prepared.points.size() >= static_cast<std::size_t>(options_.matcher.min_points);
      if (options_.odometry_bridges_failures && with_odometry) {
        if (anchors) {
          matching::MatchResult bridge;
          bridge.status = matching::MatchStatus::kOk;
          bridge.reference_T_current = guess;
          bridge.covariance = OdometryCovariance(guess);
          last_good_.reset();
          AddNodeHere(scan, std::move(prepared), bridge);
          ++stats_.bridges;
          event = ScanEvent::kBridged;
        }
      } else if (++failures_ >= options_.lost_after_failures && anchors) {
        event = StartComponent(scan, world_T_robot(), ScanEvent::kLost);
      }
    }
    last_motion_ = (event == ScanEvent::kRelocalized || event == ScanEvent::kLost)
                       ? SE2()
                       : Between(before, world_T_robot());
  }
  if (odom) last_odom_ = odom;
  Record(scan->timestamp_s);
  return event;
}

std::vector<std::pair<double, SE2>> WorldTrajectory(const std::vector<TrajectoryEntry>& trajectory,
                                                    const graph::GraphData& data) {
  std::vector<std::pair<double, SE2>> out;
  out.reserve(trajectory.size());
  for (const auto& e : trajectory) {
    const graph::Node* n = data.FindNode(e.node);
    if (n != nullptr) out.emplace_back(e.timestamp_s, n->world_T_node * e.node_T_robot);
  }
  return out;
}

}  // namespace manifold::slam

#include "slam/robot_slam.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "geometry/covariance.h"
#include "slam/path_uncertainty.h"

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
  prior_rejections += o.prior_rejections;
  map_searches += o.map_searches;
  map_matches += o.map_matches;
  refused += o.refused;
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
    case ScanEvent::kRefused: return "refused";
  }
  return "?";
}

namespace {

// The odometry repeats its reading: nothing new measured (a robot standing, or a frozen reading).
bool SameReading(const std::optional<SE2>& odom, const std::optional<SE2>& last) {
  return odom && last && odom->x() == last->x() && odom->y() == last->y() &&
         odom->theta() == last->theta();
}

matching::CorrelativeMatcherOptions CorrelativeOptions(
    const matching::WeightedScanMatcherOptions& refine, double window_m, double window_rad) {
  matching::CorrelativeMatcherOptions c;
  c.refine = refine;
  c.linear_window_m = window_m;
  c.angular_window_rad = window_rad;
  return c;
}

matching::WeightedScanMatcherOptions MapMatcherOptions(const SlamOptions& o) {
  matching::WeightedScanMatcherOptions m = o.matcher;
  m.point_to_point_without_normal =
      m.point_to_point_without_normal || o.scan_to_map_options.point_to_point;
  return m;
}

StepNoise OdometryNoise(const SlamOptions& o) {
  return {o.odometry_sigma_floor_m,   o.odometry_sigma_per_m,       o.odometry_sigma_floor_rad,
          o.odometry_sigma_rad_per_rad, o.odometry_sigma_rad_per_m, o.odometry_sigma_m_per_rad};
}

}  // namespace

RobotSlam::RobotSlam(RobotId robot, graph::Graph* graph, const SlamOptions& options,
                     const SE2& world_T_start)
    : robot_(robot), graph_(graph), options_(options), matcher_(options.matcher),
      map_matcher_(MapMatcherOptions(options)),
      fallback_(CorrelativeOptions(options.matcher, options.correlative_window_m,
                                   options.correlative_window_rad)),
      reloc_search_(CorrelativeOptions(options.matcher, options.reloc_old_window_m,
                                       options.reloc_old_window_rad)),
      world_T_start_(world_T_start),
      noise_scale_(options.prior_noise_rate) {}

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
      if (auto p = OdometryPrediction(odom)) return *p;
      return node_T_robot_ * last_motion_;  // no odometry for this step: constant velocity
  }
  return node_T_robot_;
}

std::optional<SE2> RobotSlam::OdometryPrediction(const std::optional<SE2>& odom) const {
  if (options_.motion_prior != MotionPrior::kOdometry || !odom || !anchor_ || !last_odom_) {
    return std::nullopt;
  }
  if (SameReading(odom, last_odom_)) return std::nullopt;
  SE2 node_T_anchor;
  if (anchor_->node != *current_) {
    const auto snapshot = graph_->Snapshot();
    const graph::Node* a = snapshot->FindNode(anchor_->node);
    const graph::Node* here = snapshot->FindNode(*current_);
    if (a == nullptr || here == nullptr || a->component != here->component) return std::nullopt;
    node_T_anchor = Between(here->world_T_node, a->world_T_node);
  }
  return node_T_anchor * anchor_->node_T_robot * Between(anchor_->odom, *odom);
}

StepPrior RobotSlam::MakePrior(const std::optional<SE2>& odom) const {
  StepPrior p;
  const std::optional<SE2> by_odometry = OdometryPrediction(odom);
  p.from_odometry = by_odometry.has_value();
  p.node_T_robot = by_odometry ? *by_odometry : Predict(std::nullopt);
  p.step = Between(node_T_robot_, p.node_T_robot);
  // The odometry's noise grows with what it measured since its anchor (several scans after a
  // freeze); without odometry the motion model's, with the last displacement.
  p.nominal = by_odometry
                  ? StepCovariance(Between(anchor_->odom, *odom), OdometryNoise(options_))
                  : StepCovariance(last_motion_, options_.motion_noise);
  p.covariance = noise_scale_.Scaled(p.nominal, 1.0) + pending_covariance_;
  p.search_covariance =
      noise_scale_.Scaled(p.nominal, options_.min_noise_factor) + pending_covariance_;
  return p;
}

bool RobotSlam::Agrees(const StepPrior& prior, const matching::MatchResult& m) const {
  return options_.prior_gate_chi2 <= 0.0 || PriorDistance2(prior, m) <= options_.prior_gate_chi2;
}

void RobotSlam::Visit(NodeId node) {
  recent_.erase(std::remove(recent_.begin(), recent_.end(), node), recent_.end());
  recent_.push_front(node);
  while (recent_.size() > static_cast<std::size_t>(std::max(1, options_.local_map_nodes))) {
    recent_.pop_back();
  }
}

std::vector<MapNode> RobotSlam::LocalMapNodes() {
  std::vector<MapNode> out{{&PreparedOf(*current_), SE2()}};
  const auto snapshot = graph_->Snapshot();
  const graph::Node* here = snapshot->FindNode(*current_);
  if (here == nullptr) return out;
  for (const NodeId id : recent_) {
    const graph::Node* n = snapshot->FindNode(id);
    if (id == *current_ || n == nullptr || n->component != here->component) continue;
    const SE2 rel = Between(here->world_T_node, n->world_T_node);
    if (rel.translation().Norm() > options_.local_map_radius_m) continue;
    out.push_back({&PreparedOf(id), rel});
  }
  return out;
}

const matching::LocalMap& RobotSlam::LocalMapOfRecentNodes(const std::vector<MapNode>& nodes) {
  const auto same = [](const MapNode& a, const MapNode& b) {
    return a.first == b.first && a.second.x() == b.second.x() && a.second.y() == b.second.y() &&
           a.second.theta() == b.second.theta();
  };
  if (!local_map_ || !std::equal(nodes.begin(), nodes.end(), local_map_nodes_.begin(),
                                 local_map_nodes_.end(), same)) {
    local_map_ = BuildLocalMap(nodes);
    local_map_nodes_ = nodes;
  }
  return *local_map_;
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

ScanEvent RobotSlam::Refused(const Error& error) {
  ++stats_.refused;
  last_error_ = error.Message();
  return ScanEvent::kRefused;
}

ScanEvent RobotSlam::StartComponent(std::shared_ptr<const scan::LaserScan> scan,
                                    const SE2& world_T_robot, ScanEvent event) {
  graph::NewNode n{robot_, scan->timestamp_s, world_T_robot, scan, std::nullopt};
  auto id = graph_->AddNode(n);
  if (!id.ok()) return Refused(id.error());
  prepared_.emplace(*id, matcher_.Prepare(*scan));
  current_ = *id;
  recent_.clear();
  Visit(*id);
  world_T_current_ = world_T_robot;
  node_T_robot_ = SE2();
  failures_ = 0;
  ++stats_.nodes;
  if (event == ScanEvent::kLost) ++stats_.lost;
  return event;
}

ScanEvent RobotSlam::AddNodeHere(std::shared_ptr<const scan::LaserScan> scan,
                                 matching::PreparedScan prepared, matching::MatchResult m) {
  KeptPriorCovariance(m);
  const SE2 world_T_node = world_T_current_ * m.reference_T_current;
  graph::NewNode n{robot_, scan->timestamp_s, world_T_node, scan, std::nullopt};
  auto id = graph_->AddLinkedNode(n, *current_, m.reference_T_current, m.covariance);
  if (!id.ok()) return Refused(id.error());
  prepared_.emplace(*id, std::move(prepared));
  current_ = *id;
  Visit(*id);
  world_T_current_ = world_T_node;
  node_T_robot_ = SE2();
  ++stats_.nodes;
  ++stats_.links;
  return ScanEvent::kNewNode;
}

// Along a degenerate match's weak direction the prediction stands (degenerate_keeps_prediction):
// there the link knows the displacement as the odometry (or the motion model) does.
void RobotSlam::KeptPriorCovariance(matching::MatchResult& m) const {
  if (!options_.degenerate_keeps_prediction || !m.ok() || !m.degenerate()) return;
  const SE2& d = m.reference_T_current;
  PriorCovarianceAlongWeakDirection(m,
                                    options_.motion_prior == MotionPrior::kOdometry
                                        ? OdometryCovariance(d)
                                        : StepCovariance(d, options_.motion_noise),
                                    options_.matcher.rotation_scale_m);
}

bool RobotSlam::OdometryRefuses(const matching::MatchResult& m, const SE2& prediction) const {
  const SE2 d = Between(prediction, m.reference_T_current);
  return (options_.odometry_gate_m > 0.0 && d.translation().Norm() > options_.odometry_gate_m) ||
         (options_.odometry_gate_rad > 0.0 && std::abs(d.theta()) > options_.odometry_gate_rad) ||
         (options_.odometry_gate_unsettled && !m.quality.converged);
}

Eigen::Matrix3d RobotSlam::OdometryCovariance(const SE2& d) const {
  return StepCovariance(d, OdometryNoise(options_));
}

bool RobotSlam::RelocalizationAgrees(const graph::GraphData& snapshot, const graph::Node& node,
                                     const matching::MatchResult& m,
                                     const matching::MatchResult& from_current) const {
  if (options_.prior_gate_chi2 <= 0.0) return true;
  const graph::Node* here = snapshot.FindNode(*current_);
  if (here == nullptr) return false;
  // The tracked estimate seen from `node`, uncertain by the path between the two nodes and by
  // the tracking match itself; the relocalisation's match must agree with it.
  const SE2 current_T_node = Between(here->world_T_node, node.world_T_node);
  const auto paths = PathUncertainty(snapshot, *current_, {node.id});
  const auto path = paths.find(node.id);
  if (path == paths.end()) return false;
  const SE2 node_T_current = current_T_node.Inverse();
  const Eigen::Matrix3d cov = geometry::ComposeCovariance(
      node_T_current, geometry::InverseCovariance(current_T_node, path->second),
      from_current.reference_T_current, from_current.covariance);
  StepPrior prior;
  prior.node_T_robot = node_T_current * from_current.reference_T_current;
  prior.covariance = InPoseFrame(prior.node_T_robot, cov);
  return Agrees(prior, m);
}

// Step 4: continue from an existing node of the own component when the robot is back near it.
bool RobotSlam::TryRelocalize(const matching::PreparedScan& current, const SE2& world_T_robot,
                              const matching::MatchResult& tracked) {
  if (!options_.relocalize) return false;
  // Kept along its weak direction, the tracked step is known there as the prediction knows it,
  // not by the matcher's widened variance: with that, a robot turning in place in a corridor
  // agreed with a confident wrong match 1.1 m along it (maps/large seed 6, Robot7).
  matching::MatchResult from_current = tracked;
  KeptPriorCovariance(from_current);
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
    matching::MatchResult m = old ? reloc_search_.Match(PreparedOf(c->id), current, guess)
                                  : matcher_.Match(PreparedOf(c->id), current, guess);
    // Along a corridor the match does not know where the robot is, whatever it returns there
    // (the correlative search drifts towards the node, where the overlap is largest): the
    // tracked estimate stands along the weak direction, as in tracking (MatchWithPrior). Else
    // a corridor pulls the robot back onto an old node, again and again (office seed 3).
    const bool kept = KeepPrediction(m, guess);
    if (kept) KeptPriorCovariance(m);
    if (!m.ok() || m.quality.overlap_ratio < options_.reloc_min_overlap_ratio || NeedsNewNode(m)) {
      // Kept at the guess along a corridor, the node may still be reached farther along it:
      // only a node the match itself failed on waits reloc_retry_after_nodes.
      if (old && !kept) reloc_failed_at_[c->id] = current_->index;
      continue;
    }
    if (!RelocalizationAgrees(*snapshot, *c, m, from_current)) {
      ++stats_.prior_rejections;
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
    // After a jump onto an old node the recent ones may disagree with it by the drift.
    if (old) recent_.clear();
    Visit(c->id);
    world_T_current_ = c->world_T_node;
    node_T_robot_ = m.reference_T_current;
    ++stats_.links;
    ++stats_.relocalizations;
    return true;
  }
  return false;
}

// Step 1, against the current node: on failure the last good scan becomes a node and is tried
// instead, then the correlative search seeds WSM. prior->node_T_robot follows the node.
matching::MatchResult RobotSlam::MatchNode(const matching::PreparedScan& prepared,
                                           StepPrior* prior) {
  SE2& guess = prior->node_T_robot;
  matching::MatchResult m = MatchWithPrior(PreparedOf(*current_), prepared, guess);
  if (!m.ok() && last_good_) {
    // The scan may have moved out of the node's reach: the last good scan becomes a node and
    // the match is tried again from there.
    LastGood good = std::move(*last_good_);
    last_good_.reset();
    if (AddNodeHere(good.scan, std::move(good.prepared), good.match) != ScanEvent::kRefused) {
      guess = Between(good.match.reference_T_current, guess);
      m = MatchWithPrior(PreparedOf(*current_), prepared, guess);
    }
  }
  if (!m.ok() && options_.correlative_fallback) {
    m = fallback_.Match(PreparedOf(*current_), prepared, guess);
    if (m.ok()) ++stats_.fallbacks;
  }
  return m;
}

// Step 1: a small step is matched against the current node; a large one, or one whose match
// against the node fails or disagrees with the prior, against the local map of recent nodes
// from a search over the prior's window (scan_to_map.h).
matching::MatchResult RobotSlam::MatchCurrent(const matching::PreparedScan& prepared,
                                              StepPrior* prior) {
  // Large: the prior may be off by more than the Weighted Scan Matcher's basin.
  const matching::SearchWindow window =
      WindowOf(prior->search_covariance, options_.scan_to_map_options.window);
  const bool large = options_.scan_to_map && (window.linear_m > options_.scan_to_map_step_m ||
                                              window.angular_rad > options_.scan_to_map_step_rad);
  matching::MatchResult m;
  if (!large) {
    m = MatchNode(prepared, prior);
    if (!options_.scan_to_map || (m.ok() && Agrees(*prior, m))) return m;
  }
  ++stats_.map_searches;
  ScanToMapStats map_stats;
  const std::vector<MapNode> nodes = LocalMapNodes();
  matching::MatchResult from_map =
      MatchToLocalMap(LocalMapOfRecentNodes(nodes), prepared, *prior, map_matcher_,
                      options_.scan_to_map_options, &map_stats);
  if (from_map.ok()) {
    ++stats_.map_matches;
    return from_map;
  }
  return large ? from_map : m;
}

matching::MatchResult RobotSlam::MatchWithPrior(const matching::PreparedScan& reference,
                                                const matching::PreparedScan& current,
                                                const SE2& guess) {
  matching::MatchResult m = matcher_.Match(reference, current, guess);
  if (!KeepPrediction(m, guess) && options_.degenerate_keeps_prediction) {
    ShrinkTowardsPriorAlongWeakest(m, guess, options_.matcher.degenerate_eigen_ratio,
                                   options_.near_degenerate_decades,
                                   options_.matcher.rotation_scale_m);
  }
  return m;
}

bool RobotSlam::KeepPrediction(matching::MatchResult& m, const SE2& guess) const {
  if (!m.ok() || !m.degenerate() || !options_.degenerate_keeps_prediction) return false;
  KeepPriorAlongWeakDirection(m, guess, options_.matcher.rotation_scale_m);
  return true;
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
  return AddNodeHere(std::move(scan), std::move(prepared), RefinedOnLocalMap(prepared, m));
}

// The new node's link, refined against the local map of recent nodes (more surface than the
// current node's scan alone, so less drift per link); kept only when it stays close.
matching::MatchResult RobotSlam::RefinedOnLocalMap(const matching::PreparedScan& prepared,
                                                   const matching::MatchResult& m) {
  if (!options_.scan_to_map || options_.local_map_nodes < 2) return m;
  const std::vector<MapNode> nodes = LocalMapNodes();
  if (nodes.size() < 2) return m;
  matching::MatchResult r =
      matcher_.Match(LocalMapOfRecentNodes(nodes), prepared, m.reference_T_current);
  if (!r.ok() || r.quality.degenerate_directions > m.quality.degenerate_directions) return m;
  const SE2 shift = Between(m.reference_T_current, r.reference_T_current);
  if (shift.translation().Norm() > options_.refine_max_shift_m ||
      std::abs(shift.theta()) > options_.refine_max_shift_rad) {
    return m;
  }
  return r;
}

ScanEvent RobotSlam::AddScan(std::shared_ptr<const scan::LaserScan> scan,
                             const std::optional<SE2>& odom) {
  ++stats_.scans;
  ScanEvent event;
  if (!current_) {
    event = StartComponent(scan, world_T_start_, ScanEvent::kFirstNode);
    if (event == ScanEvent::kRefused) return event;  // no node yet: nothing to record against
  } else {
    const SE2 before = world_T_robot();
    const bool odometry_repeats =
        options_.motion_prior == MotionPrior::kOdometry && SameReading(odom, last_odom_);
    StepPrior prior = MakePrior(odom);
    matching::PreparedScan prepared = matcher_.Prepare(*scan);
    matching::MatchResult m = MatchCurrent(prepared, &prior);
    const SE2 guess = prior.node_T_robot;  // relative to the node the match is against
    const bool with_odometry = prior.from_odometry;
    // A match a gate refuses (the scans agree with each other, not with the prior) is not
    // bridged: there the odometry's step is what is in doubt.
    bool refused_by_gate = false;
    if (m.ok() && with_odometry && OdometryRefuses(m, guess)) {
      m.status = matching::MatchStatus::kDiverged;  // the odometry stands against the match
      ++stats_.odometry_rejections;
      refused_by_gate = true;
    }
    if (m.ok() && options_.prior_noise_rate > 0.0) {
      noise_scale_.Observe(Between(prior.node_T_robot, m.reference_T_current), prior.nominal);
    }
    if (m.ok() && !Agrees(prior, m)) {
      m.status = matching::MatchStatus::kDiverged;  // farther from the prior than both allow
      ++stats_.prior_rejections;
      refused_by_gate = true;
    }
    if (m.ok()) {
      pending_covariance_.setZero();
      event = Track(scan, std::move(prepared), m);
    } else {
      ++stats_.failures;
      // A repeated odometry reading measured no motion: the robot stays where it was, not
      // carried on by its last displacement (a robot that stopped turning at a wall went on
      // turning in the estimate, 61 deg in 1.6 s of failed matches: maps/large seed 4).
      node_T_robot_ = odometry_repeats ? Between(world_T_current_, before) : guess;
      event = ScanEvent::kMatchFailed;
      // A scan with enough points can anchor a node: bridged by the odometry when so configured,
      // else, after lost_after_failures, a new component from the dead-reckoned pose (lost). A
      // blind scan anchors nothing: the robot stays on its node until one arrives.
      const bool anchors =
          prepared.points.size() >= static_cast<std::size_t>(options_.matcher.min_points);
      // Bridged only out of the node's reach, and not against a gate (odometry_bridges_failures).
      const bool out_of_reach = guess.translation().Norm() > 2.0 * options_.new_node_distance_m;
      if (options_.odometry_bridges_failures && with_odometry && !refused_by_gate && out_of_reach) {
        if (anchors) {
          matching::MatchResult bridge;
          bridge.status = matching::MatchStatus::kOk;
          bridge.reference_T_current = guess;
          bridge.covariance = OdometryCovariance(guess);
          last_good_.reset();
          event = AddNodeHere(scan, std::move(prepared), bridge);
          if (event != ScanEvent::kRefused) {
            ++stats_.bridges;
            event = ScanEvent::kBridged;
          }
        }
      } else if (++failures_ >= options_.lost_after_failures && anchors) {
        event = StartComponent(scan, world_T_robot(), ScanEvent::kLost);
      }
    }
    // A failed scan leaves the robot where the prior put it: the next prior adds this one's.
    pending_covariance_ = event == ScanEvent::kMatchFailed ? prior.covariance
                                                           : Eigen::Matrix3d::Zero();
    // A relocalisation or a new component moves the estimate, not the robot: its last
    // displacement stays the one before.
    if (event != ScanEvent::kRelocalized && event != ScanEvent::kLost) {
      last_motion_ = Between(before, world_T_robot());
    }
  }
  if (odom) {
    if (!SameReading(odom, last_odom_) || !anchor_ || event == ScanEvent::kFirstNode ||
        event == ScanEvent::kLost) {
      anchor_ = OdometryAnchor{*current_, node_T_robot_, *odom};
    }
    last_odom_ = odom;
  } else if (last_odom_) {
    // No reading for this step (a gap in the log's odometry): its next increments start here.
    anchor_ = OdometryAnchor{*current_, node_T_robot_, *last_odom_};
  }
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

#include "slam/closure_search.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <set>

#include "geometry/covariance.h"
#include "scan/laser_scan.h"
#include "slam/step_prior.h"

namespace manifold::slam {

namespace {

using geometry::SE2;
using graph::Node;

double SigmaXy(const Eigen::Matrix3d& c) {
  const Eigen::Matrix2d xy = c.topLeftCorner<2, 2>();
  return std::sqrt(std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(xy).eigenvalues().maxCoeff()));
}

// The median of the scan's echoes: how far it typically sees (0 without echoes).
double MedianRange(const scan::LaserScan& s) {
  std::vector<float> r;
  r.reserve(s.ranges_m.size());
  for (std::size_t i = 0; i < s.ranges_m.size(); ++i) {
    if (s.Valid(i)) r.push_back(s.ranges_m[i]);
  }
  if (r.empty()) return 0.0;
  const auto mid = r.begin() + static_cast<std::ptrdiff_t>(r.size() / 2);
  std::nth_element(r.begin(), mid, r.end());
  return *mid;
}

struct Candidate {
  const Node* a = nullptr;
  double distance_m = 0.0;
  Eigen::Matrix3d covariance;  // of a_T_b, in b's frame
};

// Nodes a that b may overlap, by estimate, before their drift is known: within reach of the
// largest window, facing within reach, not already linked to b.
std::vector<const Node*> Nearby(const std::map<RobotId, std::vector<const Node*>>& by_robot,
                                const Node& b, const ClosureSearchOptions& o,
                                const std::set<NodePair>& seen, double radius_m) {
  std::vector<const Node*> out;
  const double reach_m = radius_m + o.max_window_m;
  const double reach_rad = o.max_heading_rad + o.max_window_rad;
  for (const auto& [robot, nodes] : by_robot) {
    for (const Node* a : nodes) {
      if (robot == b.id.robot &&
          a->id.index + static_cast<std::uint32_t>(o.min_node_gap) > b.id.index) {
        break;  // own track, in index order: the rest are too recent
      }
      if (!o.shares_world_frame && a->component != b.component) continue;
      if ((a->world_T_node.translation() - b.world_T_node.translation()).Norm() > reach_m) continue;
      if (std::abs(geometry::AngleDiff(a->world_T_node.theta(), b.world_T_node.theta())) > reach_rad) {
        continue;
      }
      if (seen.count(Ordered(a->id, b.id)) > 0) continue;
      out.push_back(a);
    }
  }
  return out;
}

// The candidates whose drift brings them within reach, nearest first per robot.
std::vector<Candidate> WithinDrift(const PathGraph& links, const Node& b,
                                   const std::vector<const Node*>& nearby,
                                   const ClosureSearchOptions& o, double radius_m) {
  std::vector<NodeId> targets;
  for (const Node* a : nearby) targets.push_back(a->id);
  const auto paths = links.Uncertainty(b.id, targets);
  std::vector<Candidate> out;
  for (const Node* a : nearby) {
    const SE2 a_T_b = Between(a->world_T_node, b.world_T_node);
    const auto path = paths.find(a->id);
    Eigen::Matrix3d cov;
    if (path != paths.end()) {
      cov = InPoseFrame(a_T_b, geometry::InverseCovariance(a_T_b.Inverse(), path->second));
    } else {  // not linked (two robots' components, each from a known start): the least window
      const double s_m = o.min_window_m / o.sigmas, s_r = o.min_window_rad / o.sigmas;
      cov = Eigen::Vector3d(s_m * s_m, s_m * s_m, s_r * s_r).asDiagonal();
    }
    const double d = a_T_b.translation().Norm();
    if (d - o.sigmas * SigmaXy(cov) > radius_m) continue;
    if (std::abs(a_T_b.theta()) - o.sigmas * std::sqrt(cov(2, 2)) > o.max_heading_rad) continue;
    out.push_back({a, d, cov});
  }
  std::stable_sort(out.begin(), out.end(), [](const Candidate& x, const Candidate& y) {
    return x.a->id.robot != y.a->id.robot ? x.a->id.robot < y.a->id.robot
                                          : x.distance_m < y.distance_m;
  });
  std::vector<Candidate> kept;
  std::map<RobotId, int> per_robot;
  for (const Candidate& c : out) {
    if (per_robot[c.a->id.robot]++ < o.candidates_per_robot) kept.push_back(c);
  }
  return kept;
}

// How far a closure moves b from its estimate (world frame): translation and heading.
struct Correction {
  geometry::Point2 shift;
  double turn_rad = 0.0;
};

Correction CorrectionOf(const graph::GraphData& data, const FoundClosure& f) {
  const SE2& world_T_a = data.FindNode(f.a)->world_T_node;
  const SE2& world_T_b = data.FindNode(f.b)->world_T_node;
  const SE2 moved = world_T_a * f.a_T_b;
  return {moved.translation() - world_T_b.translation(),
          geometry::AngleDiff(moved.theta(), world_T_b.theta())};
}

}  // namespace

std::vector<FoundClosure> ConsistentClosures(const graph::GraphData& data,
                                             std::vector<FoundClosure> found,
                                             const ClosureSearchOptions& o,
                                             ClosureCandidateStats* stats) {
  if (!o.consensus) return found;
  std::vector<Correction> corrections;
  std::vector<bool> far;
  for (const FoundClosure& f : found) {
    corrections.push_back(CorrectionOf(data, f));
    far.push_back(corrections.back().shift.Norm() > o.min_window_m ||
                  std::abs(corrections.back().turn_rad) > o.min_window_rad);
  }
  std::vector<FoundClosure> kept;
  for (std::size_t i = 0; i < found.size(); ++i) {
    int support = 0, against = 0;
    for (std::size_t j = 0; far[i] && j < found.size(); ++j) {
      if (j == i || found[j].a.robot != found[i].a.robot || found[j].b.robot != found[i].b.robot ||
          found[j].b == found[i].b) {
        continue;
      }
      // The same revisit: b's near each other on their track, a's near each other on theirs.
      const long gap_b = std::labs(static_cast<long>(found[j].b.index) -
                                   static_cast<long>(found[i].b.index));
      const long gap_a = std::labs(static_cast<long>(found[j].a.index) -
                                   static_cast<long>(found[i].a.index));
      if (gap_b > o.consensus_nodes || gap_a > o.consensus_nodes) continue;
      if ((corrections[j].shift - corrections[i].shift).Norm() <= o.consensus_m &&
          std::abs(corrections[j].turn_rad - corrections[i].turn_rad) <= o.consensus_rad) {
        ++support;
      } else if (corrections[i].shift.Norm() <= found[j].window_m &&
                 std::abs(corrections[i].turn_rad) <= found[j].window_rad) {
        ++against;  // j's search could have found i's correction, and found another
      }
    }
    if (!far[i] || against <= support) {
      kept.push_back(found[i]);
    } else {
      ++stats->refused_without_consensus;
    }
  }
  stats->accepted = kept.size();
  return kept;
}

std::vector<FoundClosure> SearchClosures(
    const graph::GraphData& data, const ClosureSearchOptions& o,
    const matching::WeightedScanMatcher& matcher, const std::map<RobotId, std::uint32_t>& first_b,
    const std::vector<std::pair<NodeId, NodeId>>& linked,
    std::unordered_map<NodeId, matching::PreparedScan>* prepared, ClosureCandidateStats* stats) {
  std::map<RobotId, std::vector<const Node*>> by_robot;
  data.ForEachNode([&](const Node& n) {
    if (n.scan) by_robot[n.id.robot].push_back(&n);
  });
  std::set<NodePair> seen;
  for (const auto& [x, y] : linked) seen.insert(Ordered(x, y));
  auto prepare = [&](const Node& n) -> const matching::PreparedScan& {
    auto it = prepared->find(n.id);
    if (it == prepared->end()) it = prepared->emplace(n.id, matcher.Prepare(*n.scan)).first;
    return it->second;
  };
  const PathGraph paths(data, o.drift);
  ScanToMapOptions match = o.match;
  match.window = {o.sigmas, o.min_window_m, o.max_window_m, o.min_window_rad, o.max_window_rad};
  std::vector<FoundClosure> out;
  const std::size_t stride = static_cast<std::size_t>(std::max(1, o.stride));
  for (const auto& [robot_b, nodes_b] : by_robot) {
    const auto first = first_b.find(robot_b);
    for (std::size_t k = 0; k < nodes_b.size(); k += stride) {
      const Node& b = *nodes_b[k];
      if (first != first_b.end() && b.id.index < first->second) continue;
      const double radius_m =
          o.radius_per_median_range > 0.0
              ? std::max(o.radius_m, o.radius_per_median_range * MedianRange(*b.scan))
              : o.radius_m;
      const std::vector<const Node*> nearby = Nearby(by_robot, b, o, seen, radius_m);
      if (nearby.empty()) continue;
      for (const Candidate& c : WithinDrift(paths, b, nearby, o, radius_m)) {
        seen.insert(Ordered(c.a->id, b.id));
        ++stats->pairs;
        StepPrior prior;
        prior.node_T_robot = Between(c.a->world_T_node, b.world_T_node);
        const Eigen::Vector3d margin(o.margin_m / o.sigmas, o.margin_m / o.sigmas,
                                     o.margin_rad / o.sigmas);
        prior.covariance = c.covariance + Eigen::Matrix3d(margin.cwiseAbs2().asDiagonal());
        prior.search_covariance = prior.covariance;
        // a's local map: its track's neighbours, placed by their estimates in a's frame.
        std::vector<MapNode> nodes{{&prepare(*c.a), SE2()}};
        for (const Node* n : by_robot.at(c.a->id.robot)) {
          const long gap = std::labs(static_cast<long>(n->id.index) - static_cast<long>(c.a->id.index));
          if (n == c.a || gap > o.map_nodes / 2) continue;
          // Never b's own recent track (b itself, placed by the estimate under test).
          if (n->id.robot == b.id.robot &&
              n->id.index + static_cast<std::uint32_t>(o.min_node_gap) > b.id.index) {
            continue;
          }
          const SE2 rel = Between(c.a->world_T_node, n->world_T_node);
          if (rel.translation().Norm() <= o.map_radius_m) nodes.push_back({&prepare(*n), rel});
        }
        ScanToMapStats s2m;
        const matching::MatchResult m = MatchToLocalMap(nodes, prepare(b), prior, matcher, match, &s2m);
        stats->searched += s2m.searches;
        stats->found += s2m.found;
        stats->refused_ambiguous += s2m.ambiguous;
        if (!m.ok() || m.degenerate() || m.quality.overlap_ratio < o.min_overlap_ratio) continue;
        if (o.gate_chi2 > 0.0 && PriorDistance2(prior, m) > o.gate_chi2) {
          ++stats->refused_by_gate;
          continue;
        }
        ++stats->accepted;
        const matching::SearchWindow window = WindowOf(prior.search_covariance, match.window);
        out.push_back({c.a->id, b.id, m.reference_T_current, m.covariance, window.linear_m,
                       window.angular_rad});
      }
    }
  }
  return ConsistentClosures(data, std::move(out), o, stats);
}

}  // namespace manifold::slam

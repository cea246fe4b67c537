#include "slam/loop_closure.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <set>
#include <unordered_map>
#include <vector>

#include <Eigen/LU>

#include "graph/graph.h"
#include "graph/pose_graph.h"
#include "matching/correlative_matcher.h"
#include "matching/prepared_scan.h"
#include "optimization/pose_graph_optimizer.h"

namespace manifold::slam {

namespace {

using geometry::SE2;

// Two nodes of one robot's track fewer than `gap` nodes apart: neighbours, whose relative pose
// the track's own links already give (not a loop).
bool NearOnOneTrack(NodeId a, NodeId b, int gap) {
  return a.robot == b.robot &&
         std::abs(static_cast<long>(a.index) - static_cast<long>(b.index)) < gap;
}

struct Sighting {
  NodeId node;
  geometry::Point2 node_p;
};

// Observations eligible for pairing: per landmark, ordered by node id, a robot's sightings
// thinned to one per min_node_gap nodes.
std::map<LandmarkId, std::vector<Sighting>> EligibleSightings(const graph::GraphData& data,
                                                            int min_gap) {
  std::map<LandmarkId, std::vector<Sighting>> all;
  data.observations().ForEach([&](const graph::LandmarkObservation& o) {
    if (data.FindNode(o.node) != nullptr) all[o.landmark].push_back({o.node, o.node_p_landmark});
  });
  std::map<LandmarkId, std::vector<Sighting>> out;
  for (auto& [id, list] : all) {
    std::stable_sort(list.begin(), list.end(),
                     [](const Sighting& a, const Sighting& b) { return a.node < b.node; });
    std::vector<Sighting> kept;
    for (const Sighting& s : list) {
      const bool near_kept = std::any_of(kept.begin(), kept.end(), [&](const Sighting& k) {
        return NearOnOneTrack(k.node, s.node, min_gap);
      });
      if (!near_kept) kept.push_back(s);
    }
    if (kept.size() >= 2) out[id] = std::move(kept);
  }
  return out;
}

using NodePair = std::pair<NodeId, NodeId>;  // ordered: first < second

NodePair Ordered(NodeId a, NodeId b) { return a < b ? NodePair{a, b} : NodePair{b, a}; }

// For every proximity_stride-th node b of each track: per robot, the nearest node a that is
// not b's neighbour on its own track (min_node_gap), lies within the radius and heading limit
// and is not yet linked to b. Ordered by b, then a's robot: deterministic.
std::vector<NodePair> ProximityPairs(const graph::GraphData& data, const LoopClosureOptions& o,
                                     const std::set<NodePair>& linked) {
  std::map<RobotId, std::vector<const graph::Node*>> by_robot;
  data.ForEachNode([&](const graph::Node& n) {
    if (n.scan) by_robot[n.id.robot].push_back(&n);
  });
  std::vector<NodePair> pairs;
  std::set<NodePair> seen = linked;
  const int stride = std::max(1, o.proximity_stride);
  for (const auto& [robot_b, nodes_b] : by_robot) {
    for (std::size_t k = 0; k < nodes_b.size(); k += static_cast<std::size_t>(stride)) {
      const graph::Node& b = *nodes_b[k];
      for (const auto& [robot_a, nodes_a] : by_robot) {
        const graph::Node* best = nullptr;
        double best_d = o.proximity_radius_m;
        for (const graph::Node* a : nodes_a) {
          if (robot_a == robot_b &&
              a->id.index + static_cast<std::uint32_t>(o.proximity_min_node_gap) > b.id.index) {
            continue;  // own track: only nodes well before b
          }
          if (!o.shares_world_frame && a->component != b.component) continue;
          const double d = (a->world_T_node.translation() - b.world_T_node.translation()).Norm();
          if (d > best_d) continue;
          const double dtheta =
              geometry::NormalizeAngle(a->world_T_node.theta() - b.world_T_node.theta());
          if (std::abs(dtheta) > o.proximity_max_heading_rad) continue;
          if (seen.count(Ordered(a->id, b.id)) > 0) continue;
          best = a;
          best_d = d;
        }
        if (best == nullptr) continue;
        seen.insert(Ordered(best->id, b.id));
        pairs.emplace_back(best->id, b.id);
      }
    }
  }
  return pairs;
}

// Refits every component of `work` that has a loop link, from its current poses, and writes
// the poses back. report.chi2_before is taken on the first pass, chi2_after on every pass.
Status Refit(graph::Graph& work, const LoopClosureOptions& options, LoopClosureReport& report,
             bool first_pass) {
  const auto linked = work.Snapshot();
  std::unordered_map<NodeId, SE2> poses;
  double chi2_before = 0.0, chi2_after = 0.0;
  const Eigen::Vector3d floor(options.covariance_floor_m * options.covariance_floor_m,
                              options.covariance_floor_m * options.covariance_floor_m,
                              options.covariance_floor_rad * options.covariance_floor_rad);
  for (const graph::Component& c : linked->components()) {
    bool has_loop = false;
    for (const graph::Link* l : linked->LinksOf(c.id)) {
      has_loop = has_loop || l->kind == graph::LinkKind::kLoopClosure;
    }
    if (!has_loop) continue;
    auto pg = graph::ToPoseGraph(*linked, c.id);
    if (!pg) return pg.error();
    if (floor.sum() > 0.0) {
      for (auto& e : pg->graph.edges) {
        const Eigen::Matrix3d cov = e.information.inverse();
        e.information = (cov + floor.asDiagonal().toDenseMatrix()).inverse();
      }
    }
    optimization::OptimizerOptions oo;
    if (options.loss_scale > 0.0) {
      oo.loss = optimization::RobustLoss::kCauchy;
      oo.loss_scale = options.loss_scale;
    }
    // Every robot's first node is where the server spawned it, known exactly: all are held,
    // and the refit starts from the current poses (drift is small, no initialisation needed).
    oo.initialization = optimization::Initialization::kNone;
    for (std::size_t k = 0; k < pg->node_ids.size(); ++k) {
      if (pg->node_ids[k].index == 0) {
        if (!oo.fixed_vertex_id) {
          oo.fixed_vertex_id = pg->graph.vertices[k].id;
        } else {
          oo.also_fixed_vertex_ids.push_back(pg->graph.vertices[k].id);
        }
      }
    }
    auto solved = optimization::OptimizePoseGraph(pg->graph, oo);
    if (!solved) return solved.error();
    chi2_before += solved->summary.chi2_initial;
    chi2_after += solved->summary.chi2_final;
    if (!solved->summary.usable) continue;
    for (const auto& [id, pose] : graph::ToNodePoses(*pg, solved->poses)) poses[id] = pose;
  }
  if (first_pass) report.chi2_before = chi2_before;
  report.chi2_after = chi2_after;
  if (poses.empty()) return OkStatus();
  return work.SetPoses(poses);
}

}  // namespace

Result<LoopClosureResult> CloseLoops(const graph::GraphData& data,
                                     const LoopClosureOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  LoopClosureResult result;
  LoopClosureReport& report = result.report;
  report.components_before = data.components().size();
  graph::Graph work(data);

  matching::CorrelativeMatcherOptions search;
  search.refine = options.matcher;
  search.linear_window_m = options.search_window_m;
  search.angular_window_rad = options.search_window_rad;
  const matching::CorrelativeMatcher matcher(search);
  std::unordered_map<NodeId, matching::PreparedScan> prepared;
  auto prepare = [&](const graph::Node& n) -> const matching::PreparedScan& {
    auto it = prepared.find(n.id);
    if (it == prepared.end()) {
      it = prepared.emplace(n.id, matching::Prepare(*n.scan, options.matcher.model)).first;
    }
    return it->second;
  };
  // Matches b's scan against a's from the guess; a match that holds (not degenerate, enough
  // overlap, near the guess: a search near its window's edge is more likely an alias) becomes a
  // loop-closure link. True when the link was added.
  auto close = [&](const matching::CorrelativeMatcher& m, const graph::Node& a,
                   const graph::Node& b, const SE2& guess, double max_from_guess_m) {
    const matching::MatchResult r = m.Match(prepare(a), prepare(b), guess);
    if (!r.ok() || r.degenerate() || r.quality.overlap_ratio < options.min_overlap_ratio ||
        (r.reference_T_current.translation() - guess.translation()).Norm() > max_from_guess_m) {
      return false;
    }
    const graph::Link link{a.id, b.id, r.reference_T_current, r.covariance,
                           graph::LinkKind::kLoopClosure};
    if (!work.AddLink(link).ok()) return false;
    result.added_links.push_back(link);
    return true;
  };

  for (const auto& [landmark, sightings] : EligibleSightings(data, options.min_node_gap)) {
    ++report.landmarks;
    int pairs = 0;
    // Each later sighting is paired with the earlier one whose node, after the landmark's
    // correction, lies nearest: the two scans then overlap most.
    for (std::size_t k = 1; k < sightings.size() && pairs < options.max_pairs_per_landmark; ++k) {
      const graph::Node* b = data.FindNode(sightings[k].node);
      const geometry::Point2 from_b = b->world_T_node * sightings[k].node_p;
      const graph::Node* a = nullptr;
      SE2 world_T_b;
      double best = options.max_node_distance_m;
      for (std::size_t j = 0; j < k; ++j) {
        const graph::Node* cand = data.FindNode(sightings[j].node);
        if (NearOnOneTrack(cand->id, b->id, options.min_node_gap) || !cand->scan || !b->scan) {
          continue;
        }
        // Where b would be if it agreed with cand about the landmark.
        const geometry::Point2 shift = cand->world_T_node * sightings[j].node_p - from_b;
        if (shift.Norm() > options.max_correction_m) continue;
        const SE2 moved(b->world_T_node.x() + shift.x, b->world_T_node.y() + shift.y,
                        b->world_T_node.theta());
        const double d = (moved.translation() - cand->world_T_node.translation()).Norm();
        if (d <= best) {
          best = d;
          a = cand;
          world_T_b = moved;
        }
      }
      if (a == nullptr) continue;
      ++pairs;
      ++report.candidates;
      const SE2 guess = a->world_T_node.Inverse() * world_T_b;
      if (close(matcher, *a, *b, guess, options.max_match_from_guess_m)) ++report.links;
    }
  }

  // Proximity closures from the current estimates, then the refit; later passes start from
  // the refitted poses, where closures the drift had hidden come within reach.
  matching::CorrelativeMatcherOptions near = search;
  near.linear_window_m = options.proximity_window_m;
  near.angular_window_rad = options.proximity_window_rad;
  const matching::CorrelativeMatcher near_matcher(near);
  const int passes = options.proximity ? std::max(1, options.proximity_passes) : 1;
  for (int pass = 0; pass < passes; ++pass) {
    const auto current = work.Snapshot();
    if (options.proximity) {
      std::set<NodePair> linked;
      current->links().ForEach(
          [&](const graph::Link& l) { linked.insert(Ordered(l.from, l.to)); });
      for (const auto& [ida, idb] : ProximityPairs(*current, options, linked)) {
        const graph::Node* a = current->FindNode(ida);
        const graph::Node* b = current->FindNode(idb);
        ++report.proximity_candidates;
        const SE2 guess = a->world_T_node.Inverse() * b->world_T_node;
        if (close(near_matcher, *a, *b, guess,
                  NearOnOneTrack(a->id, b->id, options.min_node_gap)
                      ? options.proximity_recent_max_match_from_guess_m
                      : options.proximity_max_match_from_guess_m)) {
          ++report.proximity_links;
        }
      }
    }
    if (Status st = Refit(work, options, report, pass == 0); !st) return st.error();
  }
  result.graph = work.Snapshot();
  report.components_after = result.graph->components().size();
  report.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace manifold::slam

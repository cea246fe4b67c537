#include "slam/loop_closure.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>
#include <vector>

#include "geometry/covariance.h"
#include "graph/graph.h"
#include "graph/pose_graph.h"
#include "matching/correlative_matcher.h"
#include "matching/prepared_scan.h"
#include "optimization/pose_graph_optimizer.h"
#include "slam/closure_search.h"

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

// Every robot's first node is where the server spawned it, known exactly: the refit holds it.
bool HeldByRefit(const NodeId& n) { return n.index == 0; }

bool IsClosure(graph::LinkKind kind) {
  return kind == graph::LinkKind::kLoopClosure || kind == graph::LinkKind::kLandmarkMerge ||
         kind == graph::LinkKind::kReloc;
}

// Which edges of the component's pose graph get the robust loss: closures (some closure link
// between the two vertices) other than the `trusted` pairs (closures through a unique landmark).
std::vector<bool> ClosureEdges(const graph::GraphData& data, graph::ComponentId component,
                               const graph::ComponentPoseGraph& pg,
                               const std::set<NodePair>& trusted) {
  std::unordered_map<NodeId, std::int64_t> vertex;
  for (std::size_t k = 0; k < pg.node_ids.size(); ++k) {
    vertex[pg.node_ids[k]] = static_cast<std::int64_t>(k);
  }
  std::set<std::pair<std::int64_t, std::int64_t>> closures;
  for (const graph::Link* l : data.LinksOf(component)) {
    if (IsClosure(l->kind) && trusted.count(Ordered(l->from, l->to)) == 0) {
      closures.insert({vertex.at(l->from), vertex.at(l->to)});
    }
  }
  std::vector<bool> out;
  out.reserve(pg.graph.edges.size());
  for (const auto& e : pg.graph.edges) out.push_back(closures.count({e.from, e.to}) > 0);
  return out;
}

// Whitened residual norm of a link at the poses of `data` (its covariance floored as in the
// refit).
// Added to every link's covariance before the refit, and wherever a residual is weighed as the
// refit weighs it (covariance_floor_*).
Eigen::Matrix3d CovarianceFloor(const LoopClosureOptions& o) {
  return Eigen::Vector3d(o.covariance_floor_m * o.covariance_floor_m,
                         o.covariance_floor_m * o.covariance_floor_m,
                         o.covariance_floor_rad * o.covariance_floor_rad)
      .asDiagonal();
}

double WhitenedResidual(const graph::GraphData& data, const graph::Link& l,
                        const LoopClosureOptions& o) {
  const graph::Node* i = data.FindNode(l.from);
  const graph::Node* j = data.FindNode(l.to);
  if (i == nullptr || j == nullptr) return 0.0;
  const Eigen::Vector3d r = graph::EdgeResidual(i->world_T_node, j->world_T_node, l.from_T_to);
  const Eigen::Matrix3d cov = geometry::InPoseFrame(l.from_T_to, l.covariance) + CovarianceFloor(o);
  return std::sqrt(std::max(0.0, r.dot(cov.ldlt().solve(r))));
}

// Refits every component of `work` that has a loop link, from its current poses, and writes
// the poses back. report.chi2_before is taken on the first pass, chi2_after on every pass.
Status Refit(graph::Graph& work, const LoopClosureOptions& options, LoopClosureReport& report,
             bool first_pass, const std::set<NodePair>& trusted) {
  const auto linked = work.Snapshot();
  std::unordered_map<NodeId, SE2> poses;
  double chi2_before = 0.0, chi2_after = 0.0;
  const Eigen::Matrix3d floor = CovarianceFloor(options);
  for (const graph::Component& c : linked->components()) {
    bool has_loop = false;
    for (const graph::Link* l : linked->LinksOf(c.id)) {
      has_loop = has_loop || l->kind == graph::LinkKind::kLoopClosure;
    }
    if (!has_loop) continue;
    auto pg = graph::ToPoseGraph(*linked, c.id);
    if (!pg) return pg.error();
    const std::vector<bool> robust = ClosureEdges(*linked, c.id, *pg, trusted);
    if (floor.trace() > 0.0) {
      for (auto& e : pg->graph.edges) {
        const Eigen::Matrix3d cov = e.information.inverse();
        e.information = (cov + floor).inverse();
      }
    }
    optimization::OptimizerOptions oo;
    // Every robot's first node is where the server spawned it, known exactly: all are held,
    // and the refit starts from the current poses (drift is small, no initialisation needed).
    oo.initialization = optimization::Initialization::kNone;
    for (std::size_t k = 0; k < pg->node_ids.size(); ++k) {
      if (HeldByRefit(pg->node_ids[k])) {
        if (!oo.fixed_vertex_id) {
          oo.fixed_vertex_id = pg->graph.vertices[k].id;
        } else {
          oo.also_fixed_vertex_ids.push_back(pg->graph.vertices[k].id);
        }
      }
    }
    // First without a robust loss: a true closure after real drift is many sigmas of its own
    // tight covariance away from the drifted estimate, and a robust loss applied from there
    // would ignore it. Then, from that solution, with the Cauchy loss on the closures: where
    // the closures agree they now sit within a few sigmas and keep their full weight; one that
    // disagrees with the rest stays far and loses its pull.
    auto solved = optimization::OptimizePoseGraph(pg->graph, oo);
    if (!solved) return solved.error();
    const double chi2_initial = solved->summary.chi2_initial;
    if (options.loss_scale > 0.0 && solved->summary.usable) {
      for (std::size_t k = 0; k < pg->graph.vertices.size(); ++k) {
        pg->graph.vertices[k].pose = solved->poses[k];
      }
      for (std::size_t k = 0; k < pg->graph.landmarks.size(); ++k) {
        pg->graph.landmarks[k].position = solved->landmarks[k];
      }
      oo.loss = optimization::RobustLoss::kCauchy;
      oo.loss_scale = options.loss_scale;
      oo.robust_edges = robust;
      solved = optimization::OptimizePoseGraph(pg->graph, oo);
      if (!solved) return solved.error();
    }
    chi2_before += chi2_initial;
    chi2_after += solved->summary.chi2_final;
    if (!solved->summary.usable) continue;
    for (const auto& [id, pose] : graph::ToNodePoses(*pg, solved->poses)) poses[id] = pose;
  }
  if (first_pass) report.chi2_before = chi2_before;
  report.chi2_after = chi2_after;
  if (poses.empty()) return OkStatus();
  return work.SetPoses(poses);
}

ClosureSearchOptions SearchOptionsOf(const LoopClosureOptions& o) {
  ClosureSearchOptions s;
  s.stride = o.proximity_stride;
  s.min_node_gap = o.proximity_min_node_gap;
  s.radius_m = o.proximity_radius_m;
  s.radius_per_median_range = o.proximity_radius_per_median_range;
  s.max_heading_rad = o.proximity_max_heading_rad;
  s.shares_world_frame = o.shares_world_frame;
  s.sigmas = o.proximity_drift_sigmas;
  s.min_window_m = o.proximity_window_m;
  s.max_window_m = std::max(o.proximity_window_m, o.proximity_max_window_m);
  s.min_window_rad = o.proximity_window_rad;
  s.max_window_rad = std::max(o.proximity_window_rad, o.proximity_max_window_rad);
  s.match.min_score = o.proximity_min_score;
  s.match.ambiguity_ratio = o.proximity_ambiguity_ratio;
  s.match.ambiguity_radius_m = o.proximity_ambiguity_radius_m;
  s.min_overlap_ratio = o.min_overlap_ratio;
  s.gate_chi2 = o.gate_chi2;
  s.consensus = o.proximity_consensus;
  s.consensus_nodes = o.proximity_consensus_nodes;
  s.consensus_m = o.proximity_consensus_m;
  s.consensus_rad = o.proximity_consensus_rad;
  s.drift.floor_m = o.covariance_floor_m;
  s.drift.floor_rad = o.covariance_floor_rad;
  return s;
}

// `data` with the closures added and refitted. After the refit, audited twice over:
// - a closure that disagrees with the rest (audit_max_sigma) is dropped;
// - a sequential link stretched beyond audit_max_sigma means closures outvoted the track's own
//   measured step: closures that agree with each other and not with the track (a robot turning
//   on the spot, matched twice to one aliased place along a corridor, pulled its last 15 nodes
//   0.66 m off its correct step: maps/large seed 8, Robot7). The closures with an end within
//   proximity_consensus_nodes of that link on its track are dropped, on both sides of it: the
//   track's step stands, and the refit cannot say which side's closures are the wrong ones.
// Then the refit is done again without them (at most twice). The `trusted` closures (through a
// unique landmark, whose correction was bounded by max_correction_m) are neither robust nor
// audited: a lone true closure after real drift sits many sigmas of its own covariance from an
// over-confident chain, and only another closure, not the chain, could say it is wrong.
// One robot's sequential links, by the index they start from.
using Chain = std::map<std::uint32_t, const graph::Link*>;

// The segment of `robot`'s track from `reach` nodes before lo to `reach` after hi.
TrackSegment Around(RobotId robot, std::uint32_t lo, std::uint32_t hi, std::uint32_t reach) {
  return {robot, lo > reach ? lo - reach : 0u, hi + reach};
}

// The runs of 2 to `reach` consecutive links of `chain` from `start`, none in `alone`, whose
// composed step (composed covariance, each link floored as in the refit) the poses stretch
// beyond audit_max_sigma: the segment around the shortest such run, if any.
std::optional<TrackSegment> StretchedRun(const graph::GraphData& refitted, RobotId robot,
                                         const Chain& chain, Chain::const_iterator start,
                                         const std::set<std::uint32_t>& alone,
                                         const LoopClosureOptions& o, std::uint32_t reach) {
  const graph::Node* from = refitted.FindNode(start->second->from);
  if (from == nullptr) return std::nullopt;
  SE2 measured;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  std::uint32_t next = start->first;
  for (std::uint32_t k = 0; k < reach; ++k, ++next) {
    const auto it = chain.find(next);
    if (it == chain.end() || alone.count(next) > 0) return std::nullopt;
    const graph::Link& l = *it->second;
    cov =
        geometry::ComposeCovariance(measured, cov, l.from_T_to, l.covariance + CovarianceFloor(o));
    measured = measured * l.from_T_to;
    const graph::Node* to = refitted.FindNode(l.to);
    if (to == nullptr) return std::nullopt;
    if (k == 0) continue;  // one link: its own test
    const Eigen::Vector3d r = graph::EdgeResidual(from->world_T_node, to->world_T_node, measured);
    const Eigen::Matrix3d c = geometry::InPoseFrame(measured, cov);
    if (std::sqrt(std::max(0.0, r.dot(c.ldlt().solve(r)))) > o.audit_max_sigma) {
      return Around(robot, start->first, l.to.index, reach);  // the longer runs hold this one
    }
  }
  return std::nullopt;
}

Result<std::shared_ptr<const graph::GraphData>> RefitAudited(const graph::GraphData& data,
                                                            std::vector<graph::Link>* closures,
                                                            const LoopClosureOptions& options,
                                                            LoopClosureReport& report,
                                                            bool first_pass,
                                                            const std::set<NodePair>& trusted) {
  constexpr int kMaxRounds = 3;
  for (int round = 0;; ++round) {
    graph::Graph work(data);
    std::vector<graph::Link> added;
    for (const graph::Link& l : *closures) {
      if (work.AddLink(l).ok()) added.push_back(l);
    }
    *closures = std::move(added);
    if (Status st = Refit(work, options, report, first_pass && round == 0, trusted); !st) {
      return st.error();
    }
    auto refitted = work.Snapshot();
    if (options.audit_max_sigma <= 0.0 || round + 1 >= kMaxRounds) return refitted;
    const std::vector<TrackSegment> stretched = StretchedSegments(*refitted, options);
    report.sequential_stretched += stretched.size();
    const std::size_t before = closures->size();
    std::erase_if(*closures, [&](const graph::Link& l) {
      if (trusted.count(Ordered(l.from, l.to)) > 0) return false;
      for (const TrackSegment& segment : stretched) {
        if (segment.Holds(l.from) || segment.Holds(l.to)) return true;
      }
      // The closures' own audit, once: later rounds only settle stretched tracks.
      return round == 0 && WhitenedResidual(*refitted, l, options) > options.audit_max_sigma;
    });
    if (closures->size() == before) return refitted;
    report.closures_dropped += before - closures->size();
  }
}

}  // namespace

std::vector<TrackSegment> StretchedSegments(const graph::GraphData& refitted,
                                            const LoopClosureOptions& o) {
  std::vector<TrackSegment> out;
  if (o.audit_max_sigma <= 0.0) return out;
  const auto reach = static_cast<std::uint32_t>(std::max(0, o.proximity_consensus_nodes));
  // Links from a robot's first node, held at its known start by the refit, are left out: the
  // start and the first step disagree, and the closures may be what sets it right (maps/large
  // seed 10 of stop 24: a first link 9 deg off, which the closures at the crowded start mended).
  std::map<RobotId, Chain> chains;
  refitted.links().ForEach([&](const graph::Link& l) {
    if (l.kind != graph::LinkKind::kOdometry || l.from.robot != l.to.robot) return;
    if (HeldByRefit(l.from) || HeldByRefit(l.to)) return;
    if (l.to.index == l.from.index + 1) {
      chains[l.from.robot][l.from.index] = &l;  // tested below, alone and in runs
    } else if (WhitenedResidual(refitted, l, o) > o.audit_max_sigma) {
      out.push_back(Around(l.from.robot, std::min(l.from.index, l.to.index),
                           std::max(l.from.index, l.to.index), reach));
    }
  });
  // A run of up to proximity_consensus_nodes consecutive links, none of them stretched alone:
  // closures may squeeze a corridor's track by a little at each of several links, each within
  // the bound and the run far beyond it (maps/large seed 6 of stop 26: four links along a
  // corridor, each about 4.3 sigma, the run 1.6 m short, 8 sigma). Overlapping runs are one
  // segment.
  for (const auto& [robot, chain] : chains) {
    std::set<std::uint32_t> alone;  // the links stretched alone
    for (const auto& [index, link] : chain) {
      if (WhitenedResidual(refitted, *link, o) <= o.audit_max_sigma) continue;
      alone.insert(index);
      out.push_back(Around(robot, index, index + 1, reach));
    }
    std::optional<TrackSegment> open;  // the runs' segment being merged, in index order
    for (auto start = chain.begin(); start != chain.end(); ++start) {
      // Not within reach of the robot's first node: a run there is where closures mend a
      // first link that the held start and the track disagree on (as above).
      if (start->first <= reach) continue;
      const auto run = StretchedRun(refitted, robot, chain, start, alone, o, reach);
      if (!run) continue;
      if (open && run->first <= open->last) {
        open->last = std::max(open->last, run->last);
      } else {
        if (open) out.push_back(*open);
        open = run;
      }
    }
    if (open) out.push_back(*open);
  }
  return out;
}

Result<LoopClosureResult> CloseLoops(const graph::GraphData& data,
                                     const LoopClosureOptions& options,
                                     const std::map<RobotId, std::uint32_t>& first_b) {
  const auto t0 = std::chrono::steady_clock::now();
  LoopClosureResult result;
  LoopClosureReport& report = result.report;
  report.components_before = data.components().size();

  matching::CorrelativeMatcherOptions search;
  search.refine = options.matcher;
  search.linear_window_m = options.search_window_m;
  search.angular_window_rad = options.search_window_rad;
  const matching::CorrelativeMatcher matcher(search);
  // Closures after drift match against a local map of sparse scans too: point-to-point pairs
  // where no normal fits, as the front end's scan-to-map search.
  matching::WeightedScanMatcherOptions closure_options = options.matcher;
  closure_options.point_to_point_without_normal = true;
  const matching::WeightedScanMatcher closure_matcher(closure_options);
  std::unordered_map<NodeId, matching::PreparedScan> prepared;
  auto prepare = [&](const graph::Node& n) -> const matching::PreparedScan& {
    auto it = prepared.find(n.id);
    if (it == prepared.end()) {
      it = prepared.emplace(n.id, matching::Prepare(*n.scan, options.matcher.model)).first;
    }
    return it->second;
  };
  std::vector<graph::Link> closures;
  std::set<NodePair> closed;  // ordered pairs with a closure through a landmark
  // Matches b's scan against a's from the landmark's guess; a match that holds (not degenerate,
  // enough overlap, near the guess: a search near its window's edge is more likely an alias)
  // becomes a loop-closure link.
  auto close = [&](const graph::Node& a, const graph::Node& b, const SE2& guess) {
    const matching::MatchResult r = matcher.Match(prepare(a), prepare(b), guess);
    if (!r.ok() || r.degenerate() || r.quality.overlap_ratio < options.min_overlap_ratio ||
        (r.reference_T_current.translation() - guess.translation()).Norm() >
            options.max_match_from_guess_m) {
      return false;
    }
    if (!closed.insert(Ordered(a.id, b.id)).second) return false;
    closures.push_back({a.id, b.id, r.reference_T_current, r.covariance,
                        graph::LinkKind::kLoopClosure});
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
      if (close(*a, *b, guess)) ++report.links;
    }
  }

  // The landmarks' closures are refitted first, so that the proximity search starts from the
  // poses they corrected (and the uncertainty they tightened). Then proximity closures, then
  // the refit; later passes search from the refitted poses, where closures the drift had
  // hidden come within reach.
  std::shared_ptr<const graph::GraphData> current;
  if (closures.empty()) {
    current = graph::Graph(data).Snapshot();
  } else {
    auto refitted = RefitAudited(data, &closures, options, report, true, closed);
    if (!refitted) return refitted.error();
    current = *refitted;
  }
  const ClosureSearchOptions search_options = SearchOptionsOf(options);
  const int passes = options.proximity ? std::max(1, options.proximity_passes) : 1;
  for (int pass = 0; pass < passes; ++pass) {
    if (options.proximity) {
      std::vector<std::pair<NodeId, NodeId>> linked;
      current->links().ForEach([&](const graph::Link& l) { linked.emplace_back(l.from, l.to); });
      ClosureCandidateStats stats;
      for (const FoundClosure& f : SearchClosures(*current, search_options, closure_matcher,
                                                  first_b, linked, &prepared, &stats)) {
        closures.push_back({f.a, f.b, f.a_T_b, f.covariance, graph::LinkKind::kLoopClosure});
      }
      report.proximity_candidates += stats.pairs;
      report.proximity_links += stats.accepted;
      report.proximity_refused += stats.refused_by_gate;
      report.proximity_ambiguous += stats.refused_ambiguous;
      report.proximity_unconfirmed += stats.refused_without_consensus;
    }
    auto refitted = RefitAudited(data, &closures, options, report, pass == 0 && closed.empty(),
                                 closed);
    if (!refitted) return refitted.error();
    current = *refitted;
  }
  result.graph = current;
  result.added_links = closures;
  report.components_after = result.graph->components().size();
  report.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace manifold::slam

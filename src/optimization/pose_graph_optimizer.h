// Pose-graph optimisation of one component of the manifold (Pfingsthorn, Slamet, Visser 2007:
// "a global optimisation of the node poses then refits the graph"). SE(2) between-factors
// r = meas^-1 * (x_i^-1 * x_j) (graph/pose_graph.h) whitened by the square-root information,
// point factors r = R(theta_i)^T (p - t_i) - z from every sighting of a unique landmark (RFID
// tags, victims: point vertices moved by every optimisation, under the same robust loss),
// one vertex fixed for the gauge, an optional robust loss, solved with Ceres (Levenberg-
// Marquardt, sparse Cholesky) after an optional linear initialisation (initialization.h); see
// Ceres' examples/slam/pose_graph_2d. The graph goes in as a value and new poses plus a summary
// come out; the caller decides what to write back.
// chi^2 (graph::Chi2) = sum over edges of r^T Omega r with r = (t, a) from meas^-1 * (x_i^-1 x_j),
// a wrapped to (-pi, pi]; g2o's EdgeSE2 chi2, and 2 x the Ceres cost when no robust loss is used.
// On the standard datasets this reaches 215.8 (Intel), 41.16 (MITb) and 2055 (M3500b) from the
// linear initialisation, against 3291 / 5153 / 9436 from the files' own initial guesses.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/result.h"
#include "graph/pose_graph.h"

namespace manifold::optimization {

// The input value and its conversion from a manifold snapshot live in graph/pose_graph.h (so
// io/g2o.h can use them without Ceres); named here too for callers of the optimiser.
using graph::ComponentPoseGraph;
using graph::PoseGraph;
using graph::ToNodePoses;
using graph::ToPoseGraph;

enum class RobustLoss { kNone, kHuber, kCauchy };
enum class Initialization {
  kNone,    // start from the vertex poses given
  kLinear,  // orientations, then positions, by linear least squares (initialization.h)
};

struct OptimizerOptions {
  Initialization initialization = Initialization::kLinear;
  RobustLoss loss = RobustLoss::kNone;
  // Whitened residual norm sqrt(r^T Omega r) where the robust loss starts to down-weight.
  double loss_scale = 1.0;
  // The edges the loss applies to (by index in PoseGraph::edges); empty = every edge. A loss on
  // loop closures only (as Cartographer's) bounds a wrong closure's pull while the sequential
  // links keep their full weight.
  std::vector<bool> robust_edges;
  int max_iterations = 200;
  double function_tolerance = 1e-6;  // Ceres: stop when |d cost| / cost falls below
  // The vertex held fixed (gauge); none = the first vertex.
  std::optional<std::int64_t> fixed_vertex_id;
  // More vertices held at their given poses (e.g. every robot's known start). Best with
  // Initialization::kNone: a linear initialisation moves them before they are held.
  std::vector<std::int64_t> also_fixed_vertex_ids;
  int num_threads = 1;
};

struct OptimizerSummary {
  double chi2_initial = 0.0;      // at the input poses
  double chi2_initialized = 0.0;  // after the initialisation (= chi2_initial for kNone)
  double chi2_final = 0.0;        // at the returned poses (plain chi^2, no robust loss)
  double ceres_final_cost = 0.0;  // Ceres' final cost; = chi2_final / 2 without robust loss
  int iterations = 0;             // Ceres iterations
  double time_s = 0.0;            // initialisation + solve, wall clock
  bool usable = false;            // Ceres' IsSolutionUsable() (true without edges)
  std::string report;             // Ceres' brief report
};

struct OptimizerResult {
  std::vector<geometry::SE2> poses;  // one per vertex, in PoseGraph::vertices order
  // One per landmark, in PoseGraph::landmarks order: moved with the poses by the sightings.
  std::vector<geometry::Point2> landmarks;
  OptimizerSummary summary;
};

// Fails on an empty or malformed graph, bad options or an unknown fixed vertex; a solve that
// does not converge still returns, with summary.usable telling whether to trust it.
Result<OptimizerResult> OptimizePoseGraph(const PoseGraph& graph,
                                          const OptimizerOptions& options = {});

}  // namespace manifold::optimization

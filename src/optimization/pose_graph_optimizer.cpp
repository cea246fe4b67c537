#include "optimization/pose_graph_optimizer.h"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <chrono>
#include <memory>

#include "optimization/initialization.h"

namespace manifold::optimization {
namespace {

// Wraps to [-pi, pi) in a form Ceres' Jets can differentiate (as in pose_graph_2d).
template <typename T>
T WrapAngle(const T& a) {
  const T two_pi(2.0 * M_PI);
  return a - two_pi * ceres::floor((a + T(M_PI)) / two_pi);
}

// r = sqrt_info * (meas^-1 * (x_i^-1 * x_j)), the same residual as graph::EdgeResidual.
class BetweenFactor {
 public:
  BetweenFactor(const geometry::SE2& meas, const Eigen::Matrix3d& sqrt_information)
      : meas_(meas), sqrt_information_(sqrt_information) {}

  template <typename T>
  bool operator()(const T* xi, const T* xj, T* residual) const {
    const T ci = ceres::cos(xi[2]), si = ceres::sin(xi[2]);
    const T dx = xj[0] - xi[0], dy = xj[1] - xi[1];
    const T lx = ci * dx + si * dy, ly = -si * dx + ci * dy;  // x_i^-1 * x_j translation
    const T mx = lx - T(meas_.x()), my = ly - T(meas_.y());
    const T cm(meas_.cos()), sm(meas_.sin());
    Eigen::Matrix<T, 3, 1> r(cm * mx + sm * my, -sm * mx + cm * my,
                             WrapAngle(xj[2] - xi[2] - T(meas_.theta())));
    Eigen::Map<Eigen::Matrix<T, 3, 1>> out(residual);
    out = sqrt_information_.cast<T>() * r;
    return true;
  }

  static ceres::CostFunction* Create(const graph::PoseGraph::Edge& edge) {
    // Omega = L L^T, so ||L^T r||^2 = r^T Omega r.
    const Eigen::Matrix3d sym = 0.5 * (edge.information + edge.information.transpose());
    const Eigen::Matrix3d upper = sym.llt().matrixU();
    return new ceres::AutoDiffCostFunction<BetweenFactor, 3, 3, 3>(
        new BetweenFactor(edge.delta, upper));
  }

 private:
  geometry::SE2 meas_;
  Eigen::Matrix3d sqrt_information_;
};

// r = sqrt_info * (R(theta_i)^T (p - t_i) - z), the same residual as graph::SightingResidual.
class SightingFactor {
 public:
  SightingFactor(geometry::Point2 measured, const Eigen::Matrix2d& sqrt_information)
      : measured_(measured), sqrt_information_(sqrt_information) {}

  template <typename T>
  bool operator()(const T* xi, const T* p, T* residual) const {
    const T ci = ceres::cos(xi[2]), si = ceres::sin(xi[2]);
    const T dx = p[0] - xi[0], dy = p[1] - xi[1];
    Eigen::Matrix<T, 2, 1> r(ci * dx + si * dy - T(measured_.x), -si * dx + ci * dy - T(measured_.y));
    Eigen::Map<Eigen::Matrix<T, 2, 1>> out(residual);
    out = sqrt_information_.cast<T>() * r;
    return true;
  }

  static ceres::CostFunction* Create(const graph::PoseGraph::Sighting& s) {
    const Eigen::Matrix2d sym = 0.5 * (s.information + s.information.transpose());
    const Eigen::Matrix2d upper = sym.llt().matrixU();
    return new ceres::AutoDiffCostFunction<SightingFactor, 2, 3, 2>(
        new SightingFactor(s.measured, upper));
  }

 private:
  geometry::Point2 measured_;
  Eigen::Matrix2d sqrt_information_;
};

ceres::LossFunction* MakeLoss(const OptimizerOptions& o) {
  // Ceres' losses act on s = |r|^2 with the scale a on |r|.
  switch (o.loss) {
    case RobustLoss::kNone:
      return nullptr;
    case RobustLoss::kHuber:
      return new ceres::HuberLoss(o.loss_scale);
    case RobustLoss::kCauchy:
      return new ceres::CauchyLoss(o.loss_scale);
  }
  return nullptr;
}

Status Validate(const PoseGraph& graph, const OptimizerOptions& o) {
  if (graph.vertices.empty()) return Error{"empty pose graph", "OptimizePoseGraph"};
  if (!(o.loss_scale > 0.0)) return Error{"loss_scale must be > 0", "OptimizePoseGraph"};
  if (o.max_iterations < 0) return Error{"max_iterations must be >= 0", "OptimizePoseGraph"};
  if (o.num_threads < 1) return Error{"num_threads must be >= 1", "OptimizePoseGraph"};
  if (!o.robust_edges.empty() && o.robust_edges.size() != graph.edges.size()) {
    return Error{"robust_edges must name every edge", "OptimizePoseGraph"};
  }
  for (std::size_t e = 0; e < graph.edges.size(); ++e) {
    const Eigen::Matrix3d& info = graph.edges[e].information;
    if (!info.allFinite() || Eigen::LLT<Eigen::Matrix3d>(info).info() != Eigen::Success) {
      return Error{"information not positive definite", "edge " + std::to_string(e)};
    }
  }
  for (std::size_t s = 0; s < graph.sightings.size(); ++s) {
    const Eigen::Matrix2d& info = graph.sightings[s].information;
    if (!info.allFinite() || Eigen::LLT<Eigen::Matrix2d>(info).info() != Eigen::Success) {
      return Error{"information not positive definite", "sighting " + std::to_string(s)};
    }
  }
  return OkStatus();
}

Result<std::size_t> FixedIndex(const PoseGraph& graph, const OptimizerOptions& o) {
  if (!o.fixed_vertex_id) return std::size_t{0};
  for (std::size_t k = 0; k < graph.vertices.size(); ++k) {
    if (graph.vertices[k].id == *o.fixed_vertex_id) return k;
  }
  return Error{"unknown fixed vertex " + std::to_string(*o.fixed_vertex_id), "OptimizePoseGraph"};
}

// The landmarks' positions given the poses: the information-weighted mean of each one's
// sightings placed at their vertices' poses (the optimum of its point factors alone).
std::vector<geometry::Point2> PlaceLandmarks(const PoseGraph& graph,
                                             const std::vector<graph::SightingEnds>& seen,
                                             const std::vector<geometry::SE2>& poses) {
  std::vector<Eigen::Matrix2d> info(graph.landmarks.size(), Eigen::Matrix2d::Zero());
  std::vector<Eigen::Vector2d> weighted(graph.landmarks.size(), Eigen::Vector2d::Zero());
  for (std::size_t s = 0; s < seen.size(); ++s) {
    const auto& sighting = graph.sightings[s];
    const geometry::SE2& pose = poses[seen[s].vertex];
    const geometry::Point2 world = pose * sighting.measured;
    const Eigen::Matrix2d r = Eigen::Rotation2Dd(pose.theta()).toRotationMatrix();
    const Eigen::Matrix2d world_info = r * sighting.information * r.transpose();
    info[seen[s].landmark] += world_info;
    weighted[seen[s].landmark] += world_info * Eigen::Vector2d(world.x, world.y);
  }
  std::vector<geometry::Point2> out;
  for (std::size_t l = 0; l < graph.landmarks.size(); ++l) {
    if (info[l].determinant() <= 0.0) {
      out.push_back(graph.landmarks[l].position);  // never seen: as given
      continue;
    }
    const Eigen::Vector2d p = info[l].ldlt().solve(weighted[l]);
    out.push_back({p.x(), p.y()});
  }
  return out;
}

// Runs Ceres from `poses` and `landmarks` (updated in place).
ceres::Solver::Summary Refine(const PoseGraph& graph, const std::vector<graph::EdgeEnds>& ends,
                              const std::vector<graph::SightingEnds>& seen, std::size_t fixed,
                              const OptimizerOptions& o, std::vector<geometry::SE2>* poses,
                              std::vector<geometry::Point2>* landmarks) {
  std::vector<std::array<double, 3>> x(poses->size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    x[k] = {(*poses)[k].x(), (*poses)[k].y(), (*poses)[k].theta()};
  }
  std::vector<std::array<double, 2>> p(landmarks->size());
  for (std::size_t l = 0; l < p.size(); ++l) p[l] = {(*landmarks)[l].x, (*landmarks)[l].y};
  ceres::Problem problem;
  for (std::size_t e = 0; e < ends.size(); ++e) {
    const bool robust = o.robust_edges.empty() || o.robust_edges[e];
    problem.AddResidualBlock(BetweenFactor::Create(graph.edges[e]), robust ? MakeLoss(o) : nullptr,
                             x[ends[e].from].data(), x[ends[e].to].data());
  }
  for (std::size_t s = 0; s < seen.size(); ++s) {
    problem.AddResidualBlock(SightingFactor::Create(graph.sightings[s]), MakeLoss(o),
                             x[seen[s].vertex].data(), p[seen[s].landmark].data());
  }
  for (auto& block : x) {
    if (!problem.HasParameterBlock(block.data())) problem.AddParameterBlock(block.data(), 3);
  }
  problem.SetParameterBlockConstant(x[fixed].data());
  for (std::size_t k = 0; k < graph.vertices.size(); ++k) {
    const auto& also = o.also_fixed_vertex_ids;
    if (std::find(also.begin(), also.end(), graph.vertices[k].id) != also.end()) {
      problem.SetParameterBlockConstant(x[k].data());
    }
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = o.max_iterations;
  options.function_tolerance = o.function_tolerance;
  options.num_threads = o.num_threads;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  for (std::size_t k = 0; k < x.size(); ++k) (*poses)[k] = {x[k][0], x[k][1], x[k][2]};
  for (std::size_t l = 0; l < p.size(); ++l) (*landmarks)[l] = {p[l][0], p[l][1]};
  return summary;
}

}  // namespace

Result<OptimizerResult> OptimizePoseGraph(const PoseGraph& graph, const OptimizerOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (Status s = Validate(graph, options); !s.ok()) return s.error();
  auto ends = graph::ResolveEdges(graph);
  if (!ends.ok()) return ends.error();
  auto seen = graph::ResolveSightings(graph);
  if (!seen.ok()) return seen.error();
  auto fixed = FixedIndex(graph, options);
  if (!fixed.ok()) return fixed.error();

  OptimizerResult result;
  for (const auto& v : graph.vertices) result.poses.push_back(v.pose);
  for (const auto& l : graph.landmarks) result.landmarks.push_back(l.position);
  result.summary.chi2_initial = *graph::Chi2(graph, result.poses, &result.landmarks);
  if (options.initialization == Initialization::kLinear) {
    auto init = InitializeLinear(graph, *fixed);
    if (!init.ok()) return init.error();
    result.poses = std::move(*init);
    result.landmarks = PlaceLandmarks(graph, *seen, result.poses);
  }
  result.summary.chi2_initialized = *graph::Chi2(graph, result.poses, &result.landmarks);

  if (graph.edges.empty() && graph.sightings.empty()) {  // Ceres would reject an empty problem
    result.summary.chi2_final = 0.0;
    result.summary.usable = true;
    return result;
  }
  const ceres::Solver::Summary summary =
      Refine(graph, *ends, *seen, *fixed, options, &result.poses, &result.landmarks);
  result.summary.chi2_final = *graph::Chi2(graph, result.poses, &result.landmarks);
  result.summary.ceres_final_cost = summary.final_cost;
  result.summary.iterations = static_cast<int>(summary.iterations.size());
  result.summary.usable = summary.IsSolutionUsable();
  result.summary.report = summary.BriefReport();
  result.summary.time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace manifold::optimization

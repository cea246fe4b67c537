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
  for (std::size_t e = 0; e < graph.edges.size(); ++e) {
    const Eigen::Matrix3d& info = graph.edges[e].information;
    if (!info.allFinite() || Eigen::LLT<Eigen::Matrix3d>(info).info() != Eigen::Success) {
      return Error{"information not positive definite", "edge " + std::to_string(e)};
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

// Runs Ceres from `poses` (updated in place).
ceres::Solver::Summary Refine(const PoseGraph& graph, const std::vector<graph::EdgeEnds>& ends,
                              std::size_t fixed, const OptimizerOptions& o,
                              std::vector<geometry::SE2>* poses) {
  std::vector<std::array<double, 3>> x(poses->size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    x[k] = {(*poses)[k].x(), (*poses)[k].y(), (*poses)[k].theta()};
  }
  ceres::Problem problem;
  for (std::size_t e = 0; e < ends.size(); ++e) {
    problem.AddResidualBlock(BetweenFactor::Create(graph.edges[e]), MakeLoss(o),
                             x[ends[e].from].data(), x[ends[e].to].data());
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
  return summary;
}

}  // namespace

Result<OptimizerResult> OptimizePoseGraph(const PoseGraph& graph, const OptimizerOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (Status s = Validate(graph, options); !s.ok()) return s.error();
  auto ends = graph::ResolveEdges(graph);
  if (!ends.ok()) return ends.error();
  auto fixed = FixedIndex(graph, options);
  if (!fixed.ok()) return fixed.error();

  OptimizerResult result;
  for (const auto& v : graph.vertices) result.poses.push_back(v.pose);
  result.summary.chi2_initial = *graph::Chi2(graph, result.poses);
  if (options.initialization == Initialization::kLinear) {
    auto init = InitializeLinear(graph, *fixed);
    if (!init.ok()) return init.error();
    result.poses = std::move(*init);
  }
  result.summary.chi2_initialized = *graph::Chi2(graph, result.poses);

  if (graph.edges.empty()) {  // nothing to refine; Ceres would reject an empty problem
    result.summary.chi2_final = 0.0;
    result.summary.usable = true;
    return result;
  }
  const ceres::Solver::Summary summary = Refine(graph, *ends, *fixed, options, &result.poses);
  result.summary.chi2_final = *graph::Chi2(graph, result.poses);
  result.summary.ceres_final_cost = summary.final_cost;
  result.summary.iterations = static_cast<int>(summary.iterations.size());
  result.summary.usable = summary.IsSolutionUsable();
  result.summary.report = summary.BriefReport();
  result.summary.time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace manifold::optimization

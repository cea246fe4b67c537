#include "slam/step_prior.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace manifold::slam {

Eigen::Matrix3d StepCovariance(const geometry::SE2& step, const StepNoise& n) {
  const double dist = step.translation().Norm(), turn = std::abs(step.theta());
  const double s_t = n.floor_m + n.per_m * dist + n.m_per_rad * turn;
  const double s_r = n.floor_rad + n.rad_per_rad * turn + n.rad_per_m * dist;
  return Eigen::Vector3d(s_t * s_t, s_t * s_t, s_r * s_r).asDiagonal();
}

double PriorDistance2(const StepPrior& prior, const matching::MatchResult& match) {
  const geometry::SE2 e = geometry::Between(prior.node_T_robot, match.reference_T_current);
  // The match's covariance, from the node frame into the predicted pose's frame.
  const double c = prior.node_T_robot.cos(), s = prior.node_T_robot.sin();
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  r.topLeftCorner<2, 2>() << c, s, -s, c;
  const Eigen::Matrix3d total = prior.covariance + r * match.covariance * r.transpose();
  const Eigen::Vector3d v(e.x(), e.y(), e.theta());
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(total);
  if (ldlt.info() != Eigen::Success) return 0.0;
  return v.dot(ldlt.solve(v));
}

void NoiseScale::Observe(const geometry::SE2& e, const Eigen::Matrix3d& nominal) {
  const double var_t = 0.5 * (nominal(0, 0) + nominal(1, 1)), var_r = nominal(2, 2);
  if (!(var_t > 0.0) || !(var_r > 0.0)) return;
  const double t2 = (e.x() * e.x() + e.y() * e.y()) / var_t, r2 = e.theta() * e.theta() / var_r;
  mean_t_ += rate_ * (std::min(t2, cap_) - mean_t_);
  mean_r_ += rate_ * (std::min(r2, cap_) - mean_r_);
}

Eigen::Matrix3d NoiseScale::Scaled(const Eigen::Matrix3d& nominal, double min_factor) const {
  Eigen::Matrix3d out = nominal;
  out.topLeftCorner<2, 2>() *= std::max(min_factor, mean_t_ / 2.0);
  out(2, 2) *= std::max(min_factor, mean_r_);
  return out;
}

matching::SearchWindow WindowOf(const Eigen::Matrix3d& covariance, const WindowLimits& l) {
  const Eigen::Matrix2d xy = covariance.topLeftCorner<2, 2>();
  const double sigma_xy =
      std::sqrt(std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(xy).eigenvalues().maxCoeff()));
  const double sigma_t = std::sqrt(std::max(0.0, covariance(2, 2)));
  return {std::clamp(l.sigmas * sigma_xy, l.min_m, l.max_m),
          std::clamp(l.sigmas * sigma_t, l.min_rad, l.max_rad)};
}

}  // namespace manifold::slam

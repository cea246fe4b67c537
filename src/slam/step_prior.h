// The prior of one step of a robot (where the motion model puts the new scan, and how sure it is)
// and the one sanity test every accepted match passes against it: the match may differ from the
// prior by what their uncertainties allow, d^2 = e^T (Sigma_prior + Sigma_match)^-1 e below a
// chi-square bound, e the match's pose in the frame of the predicted pose. The step's
// uncertainty grows with the step (odometry: floor + per metre + per radian; constant velocity
// or no prior: the same form with wider figures), so a one-scan step of a live robot is held
// to centimetres and a keyframe step of a metre to decimetres. The same prior sizes the window
// of the correlative search that seeds matches after a large step.
#pragma once

#include <Eigen/Core>

#include "geometry/covariance.h"
#include "geometry/se2.h"
#include "matching/branch_bound_matcher.h"
#include "matching/match_result.h"

namespace manifold::slam {

// sigma_t = floor_m + per_m * distance + m_per_rad * |turn|; sigma_theta = floor_rad +
// rad_per_rad * |turn| + rad_per_m * distance (1 sigma, per step). A turn moves the laser too
// (it is rarely on the axis, and wheels slip).
struct StepNoise {
  double floor_m = 0.02;
  double per_m = 0.1;
  double floor_rad = 0.01;
  double rad_per_rad = 0.1;
  double rad_per_m = 0.05;
  double m_per_rad = 0.0;
};

struct StepPrior {
  geometry::SE2 node_T_robot;  // the predicted pose, relative to the current node
  // Covariance of the step's error (x, y, theta), in the frame of the predicted pose.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d nominal = Eigen::Matrix3d::Identity();  // the noise model's, unscaled
  // As learnt from the log (NoiseScale), which may be below the model: sizes the search.
  Eigen::Matrix3d search_covariance = Eigen::Matrix3d::Identity();
  geometry::SE2 step;  // the predicted motion since the last scan
  bool from_odometry = false;  // the odometry measured this step (else a motion model)
};

// A covariance of `pose` written in its parent's frame, expressed in the pose's own frame.
using geometry::InPoseFrame;

// Diagonal covariance of a step `step` under `noise`.
Eigen::Matrix3d StepCovariance(const geometry::SE2& step, const StepNoise& noise);

// Squared Mahalanobis distance of the match's pose from the prior's (reference_T_current is
// node_T_robot; its covariance in the node frame).
double PriorDistance2(const StepPrior& prior, const matching::MatchResult& match);

// The noise model's scale, learnt from the log: how far the matches land from the prior, as the
// running means of their squared errors under the nominal model, translation and rotation apart
// (each capped, so one wrong match moves them little), over their expected values (2 and 1).
// The gate uses the model at least (a robot whose odometry is better than the model keeps it);
// the search may shrink to what the log shows (a dense log whose constant-velocity prediction
// is good to centimetres needs no search).
class NoiseScale {
 public:
  explicit NoiseScale(double rate = 0.05, double cap = 50.0) : rate_(rate), cap_(cap) {}
  // `error`: the match in the frame of the predicted pose; `nominal`: the model's covariance.
  void Observe(const geometry::SE2& error, const Eigen::Matrix3d& nominal);
  // `nominal` with its translation and rotation variances scaled, by no less than min_factor.
  Eigen::Matrix3d Scaled(const Eigen::Matrix3d& nominal, double min_factor) const;

 private:
  double rate_, cap_;
  double mean_t_ = 2.0, mean_r_ = 1.0;
};

// The search window that holds the prior's truth with `sigmas` margin, clamped.
struct WindowLimits {
  double sigmas = 4.0;
  double min_m = 0.1, max_m = 2.0;
  double min_rad = 0.05, max_rad = 3.15;
};
matching::SearchWindow WindowOf(const Eigen::Matrix3d& covariance, const WindowLimits& limits);

}  // namespace manifold::slam

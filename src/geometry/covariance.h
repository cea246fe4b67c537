// Covariance propagation through SE2 compose and inverse (first-order, with the Jacobians of
// the (x, y, theta) parameterisation), as used for the links of the manifold graph
// (Pfingsthorn, Slamet, Visser 2007) and by the Weighted Scan Matcher (Pfister et al. 2002).
// Covariances are 3x3 over (x, y, theta), expressed in the frame the pose is written in.
#pragma once

#include <Eigen/Core>

#include "geometry/se2.h"

namespace manifold::geometry {

using Matrix3 = Eigen::Matrix3d;
using Vector3 = Eigen::Vector3d;

inline Vector3 ToVector(const SE2& p) { return {p.x(), p.y(), p.theta()}; }
inline SE2 FromVector(const Vector3& v) { return {v.x(), v.y(), v.z()}; }

// d(a*b)/da and d(a*b)/db.
Matrix3 ComposeJacobianA(const SE2& a, const SE2& b);
Matrix3 ComposeJacobianB(const SE2& a);
// d(a^-1)/da.
Matrix3 InverseJacobian(const SE2& a);

// Covariance of a*b for independent a and b.
Matrix3 ComposeCovariance(const SE2& a, const Matrix3& cov_a, const SE2& b, const Matrix3& cov_b);
// Covariance of a^-1.
Matrix3 InverseCovariance(const SE2& a, const Matrix3& cov_a);

// A covariance of `pose` written in its parent's frame, expressed in the pose's own frame
// (translation rotated by R(theta)^T). A link's covariance of i_T_j is written in i's frame;
// the residual of a pose-graph edge, meas^-1 * (x_i^-1 * x_j) (g2o's EdgeSE2), is in the
// measured j's frame, so its information is the inverse of InPoseFrame(i_T_j, covariance).
Matrix3 InPoseFrame(const SE2& pose, const Matrix3& covariance);

}  // namespace manifold::geometry

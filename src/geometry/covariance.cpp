#include "geometry/covariance.h"

namespace manifold::geometry {

Matrix3 ComposeJacobianA(const SE2& a, const SE2& b) {
  Matrix3 j = Matrix3::Identity();
  j(0, 2) = -a.sin() * b.x() - a.cos() * b.y();
  j(1, 2) = a.cos() * b.x() - a.sin() * b.y();
  return j;
}

Matrix3 ComposeJacobianB(const SE2& a) {
  Matrix3 j = Matrix3::Identity();
  j(0, 0) = a.cos();
  j(0, 1) = -a.sin();
  j(1, 0) = a.sin();
  j(1, 1) = a.cos();
  return j;
}

Matrix3 InverseJacobian(const SE2& a) {
  const double c = a.cos(), s = a.sin();
  Matrix3 j;
  j << -c, -s, s * a.x() - c * a.y(),  //
      s, -c, c * a.x() + s * a.y(),    //
      0, 0, -1;
  return j;
}

Matrix3 ComposeCovariance(const SE2& a, const Matrix3& cov_a, const SE2& b, const Matrix3& cov_b) {
  const Matrix3 ja = ComposeJacobianA(a, b);
  const Matrix3 jb = ComposeJacobianB(a);
  return ja * cov_a * ja.transpose() + jb * cov_b * jb.transpose();
}

Matrix3 InverseCovariance(const SE2& a, const Matrix3& cov_a) {
  const Matrix3 j = InverseJacobian(a);
  return j * cov_a * j.transpose();
}

Matrix3 InPoseFrame(const SE2& pose, const Matrix3& covariance) {
  Matrix3 r = Matrix3::Identity();
  r.topLeftCorner<2, 2>() << pose.cos(), pose.sin(), -pose.sin(), pose.cos();
  return r * covariance * r.transpose();
}

}  // namespace manifold::geometry

#include "geometry/covariance.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

namespace manifold::geometry {
namespace {

// Central differences of f over the three pose parameters, angle outputs wrapped.
template <typename F>
Matrix3 NumericJacobian(const SE2& at, F f) {
  Matrix3 j;
  const double h = 1e-6;
  const Vector3 x0 = ToVector(at);
  for (int k = 0; k < 3; ++k) {
    Vector3 dp = x0, dm = x0;
    dp(k) += h;
    dm(k) -= h;
    Vector3 d = ToVector(f(FromVector(dp))) - ToVector(f(FromVector(dm)));
    d(2) = NormalizeAngle(d(2));
    j.col(k) = d / (2 * h);
  }
  return j;
}

TEST(Covariance, JacobiansMatchNumericDifferences) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-3, 3), ang(-3.1, 3.1);
  for (int i = 0; i < 50; ++i) {
    const SE2 a(u(rng), u(rng), ang(rng)), b(u(rng), u(rng), ang(rng));
    EXPECT_TRUE(ComposeJacobianA(a, b).isApprox(NumericJacobian(a, [&](const SE2& x) { return x * b; }), 1e-6));
    EXPECT_TRUE(ComposeJacobianB(a).isApprox(NumericJacobian(b, [&](const SE2& x) { return a * x; }), 1e-6));
    EXPECT_TRUE(InverseJacobian(a).isApprox(NumericJacobian(a, [](const SE2& x) { return x.Inverse(); }), 1e-6));
  }
}

TEST(Covariance, ComposeMatchesMonteCarlo) {
  // Small noise keeps the first-order propagation accurate; compare with sampling.
  const SE2 a(1.0, 2.0, 0.5), b(2.0, -1.0, -0.3);
  Matrix3 ca = Vector3(1e-4, 4e-4, 1e-5).asDiagonal();
  Matrix3 cb = Vector3(9e-4, 1e-4, 4e-5).asDiagonal();
  const Matrix3 predicted = ComposeCovariance(a, ca, b, cb);
  std::mt19937 rng(3);
  std::normal_distribution<double> n;
  const int kSamples = 40000;
  Eigen::Matrix<double, 3, Eigen::Dynamic> s(3, kSamples);
  const SE2 mean = a * b;
  for (int i = 0; i < kSamples; ++i) {
    const SE2 ap(a.x() + 1e-2 * n(rng), a.y() + 2e-2 * n(rng), a.theta() + std::sqrt(1e-5) * n(rng));
    const SE2 bp(b.x() + 3e-2 * n(rng), b.y() + 1e-2 * n(rng), b.theta() + std::sqrt(4e-5) * n(rng));
    Vector3 d = ToVector(ap * bp) - ToVector(mean);
    d(2) = NormalizeAngle(d(2));
    s.col(i) = d;
  }
  const Matrix3 sampled = s * s.transpose() / kSamples;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(sampled(r, c), predicted(r, c), 0.05 * predicted.diagonal().maxCoeff()) << r << "," << c;
  // Inverse twice returns the covariance.
  EXPECT_TRUE(InverseCovariance(a.Inverse(), InverseCovariance(a, ca)).isApprox(ca, 1e-9));
}

}  // namespace
}  // namespace manifold::geometry

#include "geometry/se2.h"

#include <gtest/gtest.h>

#include <random>

namespace manifold::geometry {
namespace {

constexpr double kPi = std::numbers::pi;

void ExpectNear(const SE2& a, const SE2& b, double tol = 1e-9) {
  EXPECT_NEAR(a.x(), b.x(), tol);
  EXPECT_NEAR(a.y(), b.y(), tol);
  EXPECT_NEAR(AngleDiff(a.theta(), b.theta()), 0.0, tol);
}

TEST(NormalizeAngle, WrapsToHalfOpenInterval) {
  EXPECT_NEAR(NormalizeAngle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(NormalizeAngle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(NormalizeAngle(kPi), kPi, 1e-12);
  EXPECT_NEAR(NormalizeAngle(-3 * kPi / 2), kPi / 2, 1e-12);
  EXPECT_NEAR(NormalizeAngle(1e-15), 1e-15, 1e-20);
  EXPECT_NEAR(NormalizeAngle(100.0), std::remainder(100.0, 2 * kPi), 1e-12);
}

TEST(SE2, ComposeAndActOnPoints) {
  const SE2 a(1.0, 2.0, kPi / 2);
  const Point2 p = a * Point2{1.0, 0.0};
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.y, 3.0, 1e-12);
  const SE2 b(1.0, 0.0, kPi / 2);
  ExpectNear(a * b, SE2(1.0, 3.0, kPi));
  // Angles near +-pi compose across the cut.
  ExpectNear(SE2(0, 0, kPi - 0.1) * SE2(0, 0, 0.2), SE2(0, 0, -kPi + 0.1));
}

TEST(SE2, GroupLawsOnRandomPoses) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-5, 5), ang(-kPi, kPi);
  for (int i = 0; i < 200; ++i) {
    const SE2 a(u(rng), u(rng), ang(rng)), b(u(rng), u(rng), ang(rng)), c(u(rng), u(rng), ang(rng));
    ExpectNear((a * b) * c, a * (b * c), 1e-9);
    ExpectNear(a * a.Inverse(), SE2::Identity(), 1e-9);
    ExpectNear(a.Inverse() * a, SE2::Identity(), 1e-9);
    ExpectNear(a * Between(a, b), b, 1e-9);
    const Point2 p{u(rng), u(rng)};
    const Point2 q = a.Inverse() * (a * p);
    EXPECT_NEAR(q.x, p.x, 1e-9);
    EXPECT_NEAR(q.y, p.y, 1e-9);
  }
}

TEST(SE2, ExpLogRoundTripIncludingTinyAndLargeAngles) {
  for (double theta : {0.0, 1e-12, -1e-9, 1e-7, 1e-5, 0.3, -2.0, kPi - 1e-9, -kPi + 1e-9}) {
    const Twist2 t{0.7, -0.4, theta};
    const SE2 g = SE2::Exp(t);
    const Twist2 back = g.Log();
    EXPECT_NEAR(back.vx, t.vx, 1e-9) << theta;
    EXPECT_NEAR(back.vy, t.vy, 1e-9) << theta;
    EXPECT_NEAR(back.omega, t.omega, 1e-12) << theta;
  }
  // A pure rotation about the origin stays there; a pure translation is exact.
  ExpectNear(SE2::Exp({0, 0, 1.0}), SE2(0, 0, 1.0));
  ExpectNear(SE2::Exp({2.0, 3.0, 0.0}), SE2(2.0, 3.0, 0.0));
  // Exp of a quarter-turn arc of radius 1 ends at (1, 1).
  ExpectNear(SE2::Exp({kPi / 2, 0, kPi / 2}), SE2(1.0, 1.0, kPi / 2), 1e-12);
}

}  // namespace
}  // namespace manifold::geometry

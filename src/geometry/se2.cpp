#include "geometry/se2.h"

namespace manifold::geometry {

double NormalizeAngle(double a) {
  if (!std::isfinite(a)) return a;
  if (a > -std::numbers::pi && a <= std::numbers::pi) return a;
  a = std::remainder(a, 2.0 * std::numbers::pi);  // [-pi, pi]
  if (a <= -std::numbers::pi) a += 2.0 * std::numbers::pi;
  return a;
}

SE2::SE2(double x, double y, double theta)
    : x_(x), y_(y), theta_(NormalizeAngle(theta)), cos_(std::cos(theta_)), sin_(std::sin(theta_)) {}

SE2 SE2::operator*(const SE2& b) const {
  return {x_ + cos_ * b.x_ - sin_ * b.y_, y_ + sin_ * b.x_ + cos_ * b.y_, theta_ + b.theta_};
}

Point2 SE2::operator*(const Point2& p) const {
  return {x_ + cos_ * p.x - sin_ * p.y, y_ + sin_ * p.x + cos_ * p.y};
}

SE2 SE2::Inverse() const {
  return {-cos_ * x_ - sin_ * y_, sin_ * x_ - cos_ * y_, -theta_};
}

// V(theta) = [[s/t, -(1-c)/t], [(1-c)/t, s/t]] maps the twist's velocity to the translation.
// Near theta = 0 the Taylor series keeps it accurate.
static void VCoefficients(double theta, double* a, double* b) {
  if (std::abs(theta) < 1e-6) {
    const double t2 = theta * theta;
    *a = 1.0 - t2 / 6.0;
    *b = theta / 2.0 - theta * t2 / 24.0;
  } else {
    *a = std::sin(theta) / theta;
    *b = (1.0 - std::cos(theta)) / theta;
  }
}

SE2 SE2::Exp(const Twist2& t) {
  double a, b;
  VCoefficients(t.omega, &a, &b);
  return {a * t.vx - b * t.vy, b * t.vx + a * t.vy, t.omega};
}

Twist2 SE2::Log() const {
  double a, b;
  VCoefficients(theta_, &a, &b);
  // Inverse of [[a, -b], [b, a]].
  const double det = a * a + b * b;
  return {(a * x_ + b * y_) / det, (-b * x_ + a * y_) / det, theta_};
}

}  // namespace manifold::geometry

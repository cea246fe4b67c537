// Rigid motions of the plane. SE2 is a value type: world_T_laser = world_T_robot * robot_T_laser.
// Exp/Log follow the usual closed forms with small-angle branches (cf. Sophus, manif:
// Sola, Deray, Atchuthan, "A micro Lie theory for state estimation in robotics", 2018, App. A).
// This header is Eigen-free on purpose: it is included almost everywhere.
#pragma once

#include <cmath>
#include <numbers>

namespace manifold::geometry {

struct Point2 {
  double x = 0.0;
  double y = 0.0;
  Point2 operator+(const Point2& o) const { return {x + o.x, y + o.y}; }
  Point2 operator-(const Point2& o) const { return {x - o.x, y - o.y}; }
  Point2 operator*(double s) const { return {x * s, y * s}; }
  double Dot(const Point2& o) const { return x * o.x + y * o.y; }
  double Cross(const Point2& o) const { return x * o.y - y * o.x; }
  double Norm() const { return std::hypot(x, y); }
  double SquaredNorm() const { return x * x + y * y; }
};

// Wraps an angle to (-pi, pi].
double NormalizeAngle(double angle_rad);

// Tangent vector of SE2: (translation part, rotation).
struct Twist2 {
  double vx = 0.0;
  double vy = 0.0;
  double omega = 0.0;
};

class SE2 {
 public:
  SE2() = default;
  // theta is normalised to (-pi, pi].
  SE2(double x, double y, double theta_rad);

  static SE2 Identity() { return {}; }
  static SE2 Exp(const Twist2& t);
  Twist2 Log() const;

  double x() const { return x_; }
  double y() const { return y_; }
  double theta() const { return theta_; }
  Point2 translation() const { return {x_, y_}; }
  double cos() const { return cos_; }
  double sin() const { return sin_; }

  SE2 operator*(const SE2& b) const;       // composition: this then b (in this' frame)
  Point2 operator*(const Point2& p) const;  // act on a point
  SE2 Inverse() const;
  // Rotation-only action (for directions).
  Point2 Rotate(const Point2& p) const { return {cos_ * p.x - sin_ * p.y, sin_ * p.x + cos_ * p.y}; }

 private:
  double x_ = 0.0, y_ = 0.0, theta_ = 0.0;
  double cos_ = 1.0, sin_ = 0.0;
};

// a^-1 * b: the pose of b in a's frame.
inline SE2 Between(const SE2& a, const SE2& b) { return a.Inverse() * b; }

// Shortest angular difference a - b, in (-pi, pi].
inline double AngleDiff(double a_rad, double b_rad) { return NormalizeAngle(a_rad - b_rad); }

}  // namespace manifold::geometry

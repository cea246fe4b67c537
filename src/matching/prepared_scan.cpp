#include "matching/prepared_scan.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace manifold::matching {
namespace {

using geometry::Point2;

struct LineFit {
  Point2 normal;
  Point2 tangent;
  double normal_var_rad2 = 0.0;
  double rms_m = 0.0;  // scatter across the best line (set when there were enough neighbours)
  bool ok = false;
};

// Total-least-squares line through the neighbours of point i that lie on the same surface
// (consecutive beams, no range jump). Closed-form 2x2 eigen-analysis of the scatter.
LineFit FitLocalLine(const std::vector<PreparedPoint>& pts, std::size_t i, double dtheta,
                     const ScanModelOptions& o) {
  const PreparedPoint& c = pts[i];
  const double spacing = std::max(c.range_m * std::abs(dtheta), 1e-6);
  const int h = std::clamp(static_cast<int>(std::ceil(o.min_fit_half_span_m / spacing)),
                           o.normal_half_window_beams,
                           std::max(o.normal_half_window_beams, o.max_half_window_beams));
  const double radius = std::max(o.min_neighbor_radius_m, 2.5 * h * spacing);
  const std::size_t lo = i >= static_cast<std::size_t>(h) ? i - h : 0;
  const std::size_t hi = std::min(pts.size() - 1, i + h);
  // One pass of moments relative to the centre point (well conditioned without a 2nd pass).
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0, syy = 0.0;
  int n = 0;
  for (std::size_t j = lo; j <= hi; ++j) {
    if (std::abs(static_cast<int>(pts[j].beam) - static_cast<int>(c.beam)) > h) continue;
    const Point2 d = pts[j].p - c.p;
    if (d.SquaredNorm() > radius * radius) continue;
    sx += d.x, sy += d.y, sxx += d.x * d.x, sxy += d.x * d.y, syy += d.y * d.y;
    ++n;
  }
  LineFit fit;
  if (n < 3) return fit;
  sxx -= sx * sx / n, sxy -= sx * sy / n, syy -= sy * sy / n;  // scatter about the mean
  const double half_trace = 0.5 * (sxx + syy);
  const double disc = std::sqrt(0.25 * (sxx - syy) * (sxx - syy) + sxy * sxy);
  const double lambda_min = half_trace - disc;  // scatter across the line
  const double lambda_max = half_trace + disc;  // scatter along the line
  fit.rms_m = std::sqrt(std::max(0.0, lambda_min) / n);
  if (lambda_max <= 1e-12 || fit.rms_m > o.max_line_fit_rms_m) return fit;
  // Eigenvector of lambda_max (either row of the scatter minus lambda_max gives it).
  Point2 t = sxx >= syy ? Point2{lambda_max - syy, sxy} : Point2{sxy, lambda_max - sxx};
  const double t_norm = std::sqrt(t.SquaredNorm());
  if (t_norm <= 1e-15) return fit;
  fit.tangent = t * (1.0 / t_norm);
  fit.normal = {-fit.tangent.y, fit.tangent.x};
  // Slope variance of a least-squares line: sigma^2 / sum of squared abscissae.
  fit.normal_var_rad2 = o.range_sigma_m * o.range_sigma_m / lambda_max;
  fit.ok = true;
  return fit;
}

// The paper's per-point covariance: range noise along the beam direction b (its magnitude grows
// with the incidence angle through the beam footprint) plus the correspondence error along the
// surface tangent t, uniform over one beam spacing on the surface, rho*dtheta/cos(alpha):
//   C = sigma_rho^2 b b^T + (rho dtheta / cos alpha)^2 / 12 t t^T.
void SetPointCovariance(PreparedPoint& pt, const Point2& b, double cos_alpha, double dtheta,
                        const ScanModelOptions& o) {
  const double c = std::max(cos_alpha, o.min_incidence_cos);
  const double tan_alpha = std::sqrt(std::max(0.0, 1.0 - c * c)) / c;
  const double footprint = pt.range_m * o.beam_width_rad * tan_alpha;
  const double var_r = o.range_sigma_m * o.range_sigma_m + footprint * footprint;
  const double spacing = pt.range_m * std::abs(dtheta) / c;
  const double var_t = spacing * spacing / 12.0;
  const Point2& t = pt.tangent;
  pt.cov_xx = var_r * b.x * b.x + var_t * t.x * t.x;
  pt.cov_xy = var_r * b.x * b.y + var_t * t.x * t.y;
  pt.cov_yy = var_r * b.y * b.y + var_t * t.y * t.y;
}

// Inline rigid transform of a point (hot loop; SE2::operator* is out of line).
inline Point2 Transform(const geometry::SE2& t, const Point2& p) {
  return {t.cos() * p.x - t.sin() * p.y + t.x(), t.sin() * p.x + t.cos() * p.y + t.y()};
}

// atan2 to 2e-4 rad (a polynomial on [0, 1] with octant folding): only used to find
// the beam a point projects into (the search bound below allows for the error).
inline double FastAtan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double mx = std::max(ax, ay);
  if (mx == 0.0) return 0.0;
  const double a = std::min(ax, ay) / mx;
  const double s = a * a;
  double r = ((-0.0464964749 * s + 0.15931422) * s - 0.327622764) * s * a + a;
  if (ay > ax) r = 0.5 * std::numbers::pi - r;
  if (x < 0.0) r = std::numbers::pi - r;
  return y < 0.0 ? -r : r;
}

// The search walks outwards from q's beam and stops once the distance from q to the next beams'
// rays, rho_q * sin((k - 1/2) dtheta), exceeds the best distance found.
}  // namespace

int FindNearest(const PreparedScan& ref, const Point2& q, double gate, int max_window) {
  const Point2 ql = Transform(ref.laser_T_robot, q);
  const double range = std::sqrt(ql.SquaredNorm());
  const double inc = std::abs(ref.angle_increment_rad);
  if (range < 1e-6 || inc == 0.0) return -1;
  // Bearing from the first beam, in [-pi/2, 3pi/2) so that points just outside either edge of
  // a fan of up to 270 degrees still search the edge beams.
  double rel = FastAtan2(ql.y, ql.x) - ref.angle_min_rad;
  if (rel < -0.5 * std::numbers::pi) rel += 2.0 * std::numbers::pi;
  if (rel >= 1.5 * std::numbers::pi) rel -= 2.0 * std::numbers::pi;
  const int nbeams = static_cast<int>(ref.NumBeams());
  const double fidx = rel / ref.angle_increment_rad;
  // Round to nearest without a libm call (fidx > -1000 always: rel >= -pi/2 - fan margin).
  const int center = static_cast<int>(fidx + 1000.5) - 1000;
  const int w = std::clamp(static_cast<int>(gate / (range * inc)) + 1, 1, max_window);
  if (center < -w || center >= nbeams + w) return -1;
  int best = -1;
  double best_d2 = gate * gate;
  const Point2* pts = ref.beam_points.data();
  auto consider = [&](int b) {
    if (b < 0 || b >= nbeams) return;
    const double dx = pts[b].x - q.x, dy = pts[b].y - q.y;
    const double d2 = dx * dx + dy * dy;  // NaN for beams without a point: never below
    if (d2 < best_d2) best_d2 = d2, best = b;
  };
  consider(center);
  for (int k = 1; k <= w; ++k) {
    const double a = std::clamp((k - 0.5) * inc - 2.5e-4, 0.0, 0.5 * std::numbers::pi);
    const double ray_gap = range * a * (1.0 - a * a / 6.0);  // <= range * sin(a)
    if (ray_gap * ray_gap > best_d2) break;
    consider(center + k);
    consider(center - k);
  }
  return best < 0 ? -1 : ref.point_of_beam[best];
}

namespace {

// Removes from `raw` (valid beams in beam order) the runs that are small foreground blobs:
// narrower than max_width_m, with a jump of more than jump_m to a farther return (or no
// usable return) just outside both ends.
void DropForegroundBlobs(const scan::LaserScan& scan, std::vector<scan::ScanPoint>& raw,
                         double max_width_m, double jump_m) {
  if (raw.empty() || max_width_m <= 0.0) return;
  const auto& r = scan.ranges_m;
  // Range just outside a run end; +inf when that beam has no usable return (or is outside).
  auto outside = [&](std::int64_t beam, std::size_t raw_neighbor, bool has_neighbor) {
    if (beam < 0 || beam >= static_cast<std::int64_t>(r.size())) {
      return std::numeric_limits<double>::infinity();
    }
    if (has_neighbor && raw[raw_neighbor].beam == static_cast<std::uint32_t>(beam)) {
      return static_cast<double>(r[beam]);
    }
    return std::numeric_limits<double>::infinity();
  };
  std::vector<bool> drop(raw.size(), false);
  std::size_t begin = 0;
  while (begin < raw.size()) {
    std::size_t end = begin + 1;  // one past the run
    while (end < raw.size() && raw[end].beam == raw[end - 1].beam + 1 &&
           std::abs(r[raw[end].beam] - r[raw[end - 1].beam]) <= jump_m) {
      ++end;
    }
    const double width = (raw[end - 1].p - raw[begin].p).Norm();
    const double before = outside(static_cast<std::int64_t>(raw[begin].beam) - 1, begin - 1,
                                  begin > 0);
    const double after = outside(static_cast<std::int64_t>(raw[end - 1].beam) + 1, end,
                                 end < raw.size());
    if (width < max_width_m && before > r[raw[begin].beam] + jump_m &&
        after > r[raw[end - 1].beam] + jump_m) {
      for (std::size_t i = begin; i < end; ++i) drop[i] = true;
    }
    begin = end;
  }
  std::size_t kept = 0;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (!drop[i]) raw[kept++] = raw[i];
  }
  raw.resize(kept);
}

}  // namespace

PreparedScan Prepare(const scan::LaserScan& scan, const ScanModelOptions& options) {
  PreparedScan out;
  out.robot_T_laser = scan.robot_T_laser;
  out.laser_T_robot = scan.robot_T_laser.Inverse();
  out.angle_min_rad = scan.angle_min_rad;
  out.angle_increment_rad = scan.angle_increment_rad;
  out.timestamp_s = scan.timestamp_s;
  out.point_of_beam.assign(scan.ranges_m.size(), -1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.beam_points.assign(scan.ranges_m.size(), Point2{nan, nan});
  std::vector<scan::ScanPoint> raw = scan::ToPoints(scan, options.filter, true);
  DropForegroundBlobs(scan, raw, options.drop_blobs_narrower_than_m, options.blob_jump_m);
  out.points.resize(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    PreparedPoint& pt = out.points[i];
    pt.p = raw[i].p;
    pt.beam = raw[i].beam;
    pt.range_m = scan.ranges_m[raw[i].beam];
    out.point_of_beam[raw[i].beam] = static_cast<std::int32_t>(i);
    out.beam_points[raw[i].beam] = pt.p;
  }
  const Point2 origin = scan.robot_T_laser.translation();
  const double dtheta = scan.angle_increment_rad;
  for (std::size_t i = 0; i < out.points.size(); ++i) {
    PreparedPoint& pt = out.points[i];
    const Point2 to_point = pt.p - origin;
    const double norm = std::max(std::sqrt(to_point.SquaredNorm()), 1e-9);
    const Point2 b = to_point * (1.0 / norm);  // beam direction in the robot frame
    const LineFit fit = FitLocalLine(out.points, i, dtheta, options);
    double cos_alpha = 1.0;
    if (fit.ok) {
      const bool faces_sensor = fit.normal.Dot(b) < 0.0;
      pt.normal = faces_sensor ? fit.normal : fit.normal * -1.0;
      pt.tangent = fit.tangent;
      pt.normal_var_rad2 = fit.normal_var_rad2;
      pt.has_normal = true;
      cos_alpha = std::abs(pt.normal.Dot(b));
    } else {
      pt.normal = b * -1.0;
      pt.tangent = {-b.y, b.x};
      pt.roughness_m = fit.rms_m;
    }
    SetPointCovariance(pt, b, cos_alpha, dtheta, options);
  }
  return out;
}

}  // namespace manifold::matching

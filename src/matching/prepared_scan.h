// A laser scan prepared for the Weighted Scan Matcher (Pfister, Kriechbaum, Roumeliotis,
// Burdick, "Weighted Range Sensor Matching Algorithms for Mobile Robot Displacement
// Estimation", ICRA 2002): points in the robot frame, a local line fit (tangent, normal and
// its angular uncertainty) per point, the incidence angle, and the paper's per-point
// covariance (range noise along the beam plus the incidence-dependent correspondence term
// along the surface). Preparing is done once per scan, so a reference can be reused for many
// matches. A beam-index table lets the matcher search correspondences in a small window of
// the reference's angular order instead of a tree.
#pragma once

#include <cstdint>
#include <vector>

#include "geometry/se2.h"
#include "scan/laser_scan.h"

namespace manifold::matching {

// The sensor-noise model of the paper, and how local lines are fitted.
struct ScanModelOptions {
  scan::PointFilterOptions filter;
  double range_sigma_m = 0.01;       // range noise (1 sigma), along the beam
  double beam_width_rad = 0.0;       // footprint: adds rho * width * tan(incidence) to range noise
  double min_incidence_cos = 0.15;   // cap on 1/cos(incidence) for grazing beams
  int normal_half_window_beams = 3;  // at least this many neighbours on each side in the fit,
  double min_fit_half_span_m = 0.1;  // more where needed to span this far (short ranges),
  int max_half_window_beams = 12;    // but never more than this
  double min_neighbor_radius_m = 0.1;  // same surface: within max(this, 2.5 * h * rho * dtheta)
  double max_line_fit_rms_m = 0.03;    // fits rougher than this (corners, clutter) give no normal
  // Small foreground blobs, typically other robots of the team (they move between the two
  // scans and drag the match): a run of beams narrower than this, with a range jump of at
  // least blob_jump_m to farther returns (or no echo) on both sides, is left out of matching.
  // 0 = keep everything. The node still keeps the raw scan for the map.
  double drop_blobs_narrower_than_m = 0.0;
  double blob_jump_m = 0.3;
};

struct PreparedPoint {
  geometry::Point2 p;        // robot frame
  geometry::Point2 normal;   // unit, towards the sensor; valid when has_normal
  geometry::Point2 tangent;  // unit, along the surface (perpendicular to the beam if no fit)
  double range_m = 0.0;
  double normal_var_rad2 = 0.0;  // variance of the fitted normal's direction
  // Without a normal: the scatter of the neighbours about their best line (0 when too few
  // neighbours were near: a sparse point rather than a rough one).
  double roughness_m = 0.0;
  // Per-point covariance (robot frame), the paper's range-noise + correspondence terms.
  double cov_xx = 0.0, cov_xy = 0.0, cov_yy = 0.0;
  std::uint32_t beam = 0;
  bool has_normal = false;
};

struct PreparedScan {
  std::vector<PreparedPoint> points;
  std::vector<std::int32_t> point_of_beam;    // beam index -> index in points, or -1
  std::vector<geometry::Point2> beam_points;  // beam index -> point (NaN if none), for search
  geometry::SE2 robot_T_laser;
  geometry::SE2 laser_T_robot;
  double angle_min_rad = 0.0;
  double angle_increment_rad = 0.0;
  double timestamp_s = 0.0;
  std::size_t NumBeams() const { return point_of_beam.size(); }
};

// Builds the per-point model of a scan. Never fails; a scan without usable beams gives an
// empty point set (which the matcher rejects).
PreparedScan Prepare(const scan::LaserScan& scan, const ScanModelOptions& options = {});

// Index in ref.points of the point nearest to q (reference robot frame) within gate_m, or -1.
// Only beams within the gate's angular width around q's bearing are searched (at most
// max_window_beams each side): the scan's angular order replaces a search tree. Assumes
// angle_increment_rad > 0 and a fan of at most 270 degrees (no wrap-around at a 360 one).
int FindNearest(const PreparedScan& ref, const geometry::Point2& q, double gate_m,
                int max_window_beams);

}  // namespace manifold::matching

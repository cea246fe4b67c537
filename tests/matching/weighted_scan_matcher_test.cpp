#include "matching/weighted_scan_matcher.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <vector>

#include "support/synthetic_world.h"

namespace manifold::matching {
namespace {

using geometry::Point2;
using geometry::SE2;
using testing::Cast;

constexpr double kDeg = std::numbers::pi / 180.0;

struct Case {
  SE2 world_T_ref;
  SE2 ref_T_cur;
  SE2 guess_error;  // guess = truth * error
};

void ExpectNear(const SE2& a, const SE2& b, double tol_m, double tol_rad) {
  EXPECT_NEAR(a.x(), b.x(), tol_m);
  EXPECT_NEAR(a.y(), b.y(), tol_m);
  EXPECT_NEAR(geometry::AngleDiff(a.theta(), b.theta()), 0.0, tol_rad);
}

// Known displacements from initial errors up to 0.3 m and 10 deg: within 1 cm and 0.2 deg.
TEST(WeightedScanMatcherTest, RecoversKnownDisplacementsInRoom) {
  const testing::World world = testing::RoomWithBoxes();
  const std::vector<Case> cases = {
      {SE2(0, 0, 0), SE2(0.3, 0.1, 0.05), SE2(0.2, -0.2, 10 * kDeg)},
      {SE2(-1, 0.5, 0.4), SE2(0.2, -0.15, -0.1), SE2(-0.3, 0.0, -10 * kDeg)},
      {SE2(1, -0.5, 2.0), SE2(-0.1, 0.25, 0.2), SE2(0.0, 0.3, 5 * kDeg)},
      {SE2(0.5, 1.0, -1.2), SE2(0.4, 0.0, 0.0), SE2(0.21, 0.21, -7 * kDeg)},
      {SE2(-2, -1, 3.0), SE2(0.0, 0.0, 0.15), SE2(-0.2, 0.2, 10 * kDeg)},
  };
  const WeightedScanMatcher matcher;
  std::uint64_t seed = 10;
  for (const Case& c : cases) {
    const scan::LaserScan ref = Cast(world, c.world_T_ref, {}, seed++);
    const scan::LaserScan cur = Cast(world, c.world_T_ref * c.ref_T_cur, {}, seed++);
    const MatchResult r = matcher.Match(ref, cur, c.ref_T_cur * c.guess_error);
    ASSERT_TRUE(r.ok()) << ToString(r.status);
    EXPECT_TRUE(r.quality.converged) << r.quality.iterations;
    EXPECT_EQ(r.quality.degenerate_directions, 0);
    EXPECT_GT(r.quality.overlap_ratio, 0.7);
    EXPECT_LT(r.quality.residual_rms_m, 0.03);
    ExpectNear(r.reference_T_current, c.ref_T_cur, 0.01, 0.2 * kDeg);
  }
}

// A laser mounted off the robot centre: the match is still between robot frames.
TEST(WeightedScanMatcherTest, HandlesLaserMountOffset) {
  const testing::World world = testing::RoomWithBoxes();
  const SE2 mount(0.25, 0.05, 0.1);
  const SE2 world_T_ref(0.3, -0.2, 0.7), truth(0.25, -0.1, 0.12);
  const scan::LaserScan ref = Cast(world, world_T_ref, {}, 3, mount);
  const scan::LaserScan cur = Cast(world, world_T_ref * truth, {}, 4, mount);
  const WeightedScanMatcher matcher;
  const PreparedScan prepared = matcher.Prepare(ref);
  const MatchResult r = matcher.Match(prepared, cur, SE2(0, 0, 0));
  ASSERT_TRUE(r.ok()) << ToString(r.status);
  ExpectNear(r.reference_T_current, truth, 0.01, 0.2 * kDeg);
}

// 181-beam scans (1 deg spacing) match as well.
TEST(WeightedScanMatcherTest, RecoversDisplacementWith181Beams) {
  const testing::World world = testing::RoomWithBoxes();
  testing::LaserSpec spec;
  spec.beams = 181;
  const SE2 truth(0.2, 0.1, -0.08);
  const scan::LaserScan ref = Cast(world, SE2(0.2, 0.3, 0.3), spec, 5);
  const scan::LaserScan cur = Cast(world, SE2(0.2, 0.3, 0.3) * truth, spec, 6);
  const MatchResult r = WeightedScanMatcher().Match(ref, cur, truth * SE2(0.15, -0.15, 0.1));
  ASSERT_TRUE(r.ok()) << ToString(r.status);
  ExpectNear(r.reference_T_current, truth, 0.01, 0.2 * kDeg);
}

// A featureless corridor: the along-corridor direction is flagged weak and gets a large
// variance; across-corridor and rotation stay accurate.
TEST(WeightedScanMatcherTest, CorridorIsFlaggedDegenerateAlongItsAxis) {
  const testing::World world = testing::Corridor();
  const SE2 truth(0.5, 0.1, 0.05);
  const scan::LaserScan ref = Cast(world, SE2(0, 0, 0), {}, 7);
  const scan::LaserScan cur = Cast(world, truth, {}, 8);
  const SE2 guess = truth * SE2(0.2, 0.05, 3 * kDeg);
  const MatchResult r = WeightedScanMatcher().Match(ref, cur, guess);
  ASSERT_TRUE(r.ok()) << ToString(r.status);
  EXPECT_TRUE(r.degenerate());
  EXPECT_EQ(r.quality.degenerate_directions, 1);
  EXPECT_GT(std::abs(r.quality.degenerate_direction.x()), 0.95);  // along the corridor (x)
  EXPECT_GE(r.covariance(0, 0), 0.05 * 0.05);
  EXPECT_LT(r.covariance(1, 1), 0.01 * 0.01);
  EXPECT_NEAR(r.reference_T_current.y(), truth.y(), 0.01);
  EXPECT_NEAR(geometry::AngleDiff(r.reference_T_current.theta(), truth.theta()), 0.0, 0.2 * kDeg);
  // The truth lies within 3 sigma along the corridor.
  EXPECT_LT(std::abs(r.reference_T_current.x() - truth.x()), 3.0 * std::sqrt(r.covariance(0, 0)));
}

// The same corridor seen from a robot turned by 0.6 rad: the weak direction follows the
// corridor's axis in the reference frame, and the widening stays off the other axes.
TEST(WeightedScanMatcherTest, ObliqueCorridorWeakDirectionFollowsTheAxis) {
  const testing::World world = testing::Corridor();
  const SE2 world_T_ref(0.0, -0.2, 0.6), truth(0.3, -0.1, -0.04);
  const scan::LaserScan ref = Cast(world, world_T_ref, {}, 21);
  const scan::LaserScan cur = Cast(world, world_T_ref * truth, {}, 22);
  const MatchResult r = WeightedScanMatcher().Match(ref, cur, truth * SE2(-0.1, 0.1, 0.03));
  ASSERT_TRUE(r.ok()) << ToString(r.status);
  ASSERT_EQ(r.quality.degenerate_directions, 1);
  const Eigen::Vector3d axis(std::cos(-0.6), std::sin(-0.6), 0.0);  // corridor in ref frame
  EXPECT_GT(std::abs(r.quality.degenerate_direction.dot(axis)), 0.95);
  EXPECT_GE(axis.transpose() * r.covariance * axis, 0.05 * 0.05);
  const Eigen::Vector3d across(-axis.y(), axis.x(), 0.0);
  EXPECT_LT(across.transpose() * r.covariance * across, 0.01 * 0.01);
  EXPECT_LT(r.covariance(2, 2), std::pow(0.2 * kDeg, 2));
  // Across the corridor and in rotation the estimate is accurate.
  const Point2 err = {r.reference_T_current.x() - truth.x(), r.reference_T_current.y() - truth.y()};
  EXPECT_LT(std::abs(err.x * across.x() + err.y * across.y()), 0.01);
  EXPECT_NEAR(geometry::AngleDiff(r.reference_T_current.theta(), truth.theta()), 0.0, 0.2 * kDeg);
}

// Clutter seen only by the current scan (a person walking in) is gated out.
TEST(WeightedScanMatcherTest, IgnoresClutterMissingFromReference) {
  testing::World cluttered = testing::RoomWithBoxes();
  cluttered.AddBox(1.0, -0.6, 1.3, -0.3);
  cluttered.AddBox(-1.2, 0.8, -0.9, 1.1);
  const SE2 world_T_ref(0.0, 0.0, 0.2), truth(0.25, 0.1, 0.1);
  const scan::LaserScan ref = Cast(testing::RoomWithBoxes(), world_T_ref, {}, 31);
  const scan::LaserScan cur = Cast(cluttered, world_T_ref * truth, {}, 32);
  const MatchResult r = WeightedScanMatcher().Match(ref, cur, truth * SE2(0.15, 0.1, -0.08));
  ASSERT_TRUE(r.ok()) << ToString(r.status);
  ExpectNear(r.reference_T_current, truth, 0.01, 0.2 * kDeg);
  EXPECT_LT(r.quality.overlap_ratio, 0.97);  // the clutter's points stayed unmatched
}

// Reusing a prepared reference gives the same answer as matching the raw scans.
TEST(WeightedScanMatcherTest, PreparedReferenceMatchesRawOverload) {
  const testing::World world = testing::RoomWithBoxes();
  const SE2 truth(0.1, 0.2, -0.05);
  const scan::LaserScan ref = Cast(world, SE2(0.5, 0.0, 1.0), {}, 41);
  const scan::LaserScan cur = Cast(world, SE2(0.5, 0.0, 1.0) * truth, {}, 42);
  const WeightedScanMatcher matcher;
  const PreparedScan prepared = matcher.Prepare(ref);
  const MatchResult a = matcher.Match(ref, cur, SE2(0, 0, 0));
  const MatchResult b = matcher.Match(prepared, cur, SE2(0, 0, 0));
  const MatchResult c = matcher.Match(prepared, matcher.Prepare(cur), SE2(0, 0, 0));
  ASSERT_TRUE(a.ok());
  ExpectNear(a.reference_T_current, b.reference_T_current, 1e-12, 1e-12);
  ExpectNear(a.reference_T_current, c.reference_T_current, 1e-12, 1e-12);
  EXPECT_EQ(a.quality.correspondences, c.quality.correspondences);
}

TEST(WeightedScanMatcherTest, FailsWithoutOverlap) {
  const scan::LaserScan ref = Cast(testing::RoomWithBoxes(), SE2(0, 0, 0), {}, 9);
  const scan::LaserScan cur = Cast(testing::OtherRoom(), SE2(51.5, 51.5, 0.3), {}, 10);
  const MatchResult r = WeightedScanMatcher().Match(ref, cur, SE2(0, 0, 0));
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.status, MatchStatus::kOk);
}

TEST(WeightedScanMatcherTest, FailsOnEmptyScan) {
  const scan::LaserScan ref = Cast(testing::RoomWithBoxes(), SE2(0, 0, 0), {}, 11);
  scan::LaserScan empty = ref;
  for (float& r : empty.ranges_m) r = static_cast<float>(empty.range_max_m);
  const MatchResult r = WeightedScanMatcher().Match(ref, empty, SE2(0, 0, 0));
  EXPECT_EQ(r.status, MatchStatus::kTooFewPoints);
}

// Covariance sanity: over noise seeds in the well-constrained room, the reported covariance
// and the Monte-Carlo spread agree within a factor of 4 per axis (not over-confident).
TEST(WeightedScanMatcherTest, CovarianceMatchesMonteCarloSpread) {
  const testing::World world = testing::RoomWithBoxes();
  const SE2 world_T_ref(0.4, 0.2, 0.3), truth(0.2, -0.1, 0.06);
  const WeightedScanMatcher matcher;
  constexpr int kRuns = 40;
  std::vector<Eigen::Vector3d> errors;
  Eigen::Matrix3d reported = Eigen::Matrix3d::Zero();
  for (int i = 0; i < kRuns; ++i) {
    const scan::LaserScan ref = Cast(world, world_T_ref, {}, 1000 + 2 * i);
    const scan::LaserScan cur = Cast(world, world_T_ref * truth, {}, 1001 + 2 * i);
    const MatchResult r = matcher.Match(ref, cur, truth * SE2(0.05, -0.05, 0.02));
    ASSERT_TRUE(r.ok());
    const SE2& e = r.reference_T_current;
    errors.emplace_back(e.x() - truth.x(), e.y() - truth.y(),
                        geometry::AngleDiff(e.theta(), truth.theta()));
    reported += r.covariance / kRuns;
  }
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  for (const auto& e : errors) spread += e * e.transpose() / kRuns;
  for (int k = 0; k < 3; ++k) {
    const double ratio = reported(k, k) / spread(k, k);
    EXPECT_GT(ratio, 0.25) << "axis " << k << " over-confident";
    EXPECT_LT(ratio, 4.0) << "axis " << k << " too pessimistic";
  }
}

}  // namespace
}  // namespace manifold::matching

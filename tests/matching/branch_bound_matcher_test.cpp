#include "matching/branch_bound_matcher.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "matching/prepared_scan.h"
#include "support/synthetic_world.h"

namespace manifold::matching {
namespace {

using geometry::Point2;
using geometry::SE2;

constexpr double kDeg = std::numbers::pi / 180.0;

std::vector<Point2> PointsOf(const scan::LaserScan& s) {
  std::vector<Point2> out;
  for (const auto& p : scan::ToPoints(s)) out.push_back(p.p);
  return out;
}

// Exhaustive search of the same discretised window, for comparison.
double BestExhaustive(const BranchBoundMatcher& m, const std::vector<Point2>& cur, const SE2& guess,
                      double linear_m, double angular_rad, double res, double angle_step) {
  double best = 0.0;
  for (double a = -angular_rad; a <= angular_rad + 1e-9; a += angle_step) {
    for (double y = -linear_m; y <= linear_m + 1e-9; y += res) {
      for (double x = -linear_m; x <= linear_m + 1e-9; x += res) {
        best = std::max(best, m.Score(cur, SE2(guess.x() + x, guess.y() + y, guess.theta() + a)));
      }
    }
  }
  return best;
}

// A 1 m step with a 40 degree turn, guessed 0.7 m and 20 degrees off (far outside a scan
// matcher's basin): the search lands within one cell and one angular step of the truth.
TEST(BranchBoundMatcher, FindsALargeStepFromAFarGuess) {
  const testing::World world = testing::RoomWithBoxes();
  const SE2 world_T_ref(-1.0, 0.2, 0.1), truth(1.0, 0.05, 40 * kDeg);
  const auto ref = PointsOf(testing::Cast(world, world_T_ref, {}, 1));
  const auto cur = PointsOf(testing::Cast(world, world_T_ref * truth, {}, 2));
  for (int k = 0; k < 4; ++k) {
    const double a = k * std::numbers::pi / 2 + 0.3;
    const SE2 guess = truth * SE2(0.7 * std::cos(a), 0.7 * std::sin(a), (k % 2 ? 20 : -20) * kDeg);
    const SearchWindow window{1.0, 0.5};
    Point2 lo, hi;
    SearchRegion(cur, guess, window, &lo, &hi);
    BranchBoundOptions o;
    const BranchBoundMatcher m(ref, lo, hi, o);
    const BranchBoundResult r = m.Match(cur, guess, window, 0.1);
    ASSERT_TRUE(r.found) << k;
    EXPECT_LT(std::hypot(r.pose.x() - truth.x(), r.pose.y() - truth.y()), 0.06) << k;
    EXPECT_LT(std::abs(geometry::AngleDiff(r.pose.theta(), truth.theta())), 1.0 * kDeg) << k;
    EXPECT_GT(r.score, 0.5) << k;
    EXPECT_GT(r.score, m.Score(cur, guess) + 0.3) << k;
  }
}

// Branch and bound returns the optimum of the discretised window: no pose of an exhaustive
// search on the same grid scores better (a small window, so the exhaustive search is cheap).
TEST(BranchBoundMatcher, EqualsExhaustiveSearchOnItsGrid) {
  const testing::World world = testing::RoomWithBoxes();
  const SE2 world_T_ref(0.3, -0.4, -0.2), truth(0.4, -0.2, 0.1);
  const auto ref = PointsOf(testing::Cast(world, world_T_ref, {}, 3));
  const auto cur = PointsOf(testing::Cast(world, world_T_ref * truth, {}, 4));
  const SE2 guess = truth * SE2(0.12, -0.09, 0.03);
  BranchBoundOptions o;
  o.resolution_m = 0.05;
  o.levels = 4;
  o.max_points = 100000;
  o.min_angular_step_rad = o.max_angular_step_rad = 0.01;  // a fixed step, for the comparison
  const SearchWindow window{0.3, 0.05};
  Point2 lo, hi;
  SearchRegion(cur, guess, window, &lo, &hi);
  const BranchBoundMatcher m(ref, lo, hi, o);
  const BranchBoundResult r = m.Match(cur, guess, window, 0.0);
  ASSERT_TRUE(r.found);
  const double exhaustive = BestExhaustive(m, cur, guess, 0.3, 0.05, 0.05, 0.01);
  EXPECT_NEAR(r.score, exhaustive, 1e-9);
  EXPECT_NEAR(m.Score(cur, r.pose), r.score, 1e-9);
  // And it scored far fewer poses than the 13 x 13 x 11 of the exhaustive search.
  EXPECT_LT(r.scored, 13u * 13u * 11u / 2);
}

TEST(BranchBoundMatcher, NothingAboveTheMinimumScoreIsNotFound) {
  const testing::World world = testing::RoomWithBoxes();
  const auto ref = PointsOf(testing::Cast(world, SE2(), {}, 5));
  const auto far = PointsOf(testing::Cast(testing::OtherRoom(), SE2(51.5, 51.5, 0.0), {}, 6));
  const SearchWindow window{0.5, 0.2};
  Point2 lo, hi;
  SearchRegion(far, SE2(), window, &lo, &hi);
  const BranchBoundMatcher m(ref, lo, hi);
  EXPECT_FALSE(m.Match(far, SE2(), window, 0.3).found);
  EXPECT_FALSE(m.Match({}, SE2(), window, 0.0).found);
}

// With the best peak excluded, the search returns the best pose outside the excluded disc (the
// exhaustive optimum there). In a room with boxes that runner-up scores far below the peak; in
// a featureless corridor a pose a step along scores as well as the peak: the match is ambiguous.
TEST(BranchBoundMatcher, TheRunnerUpOutsideAnExcludedPeak) {
  BranchBoundOptions o;
  o.resolution_m = 0.05;
  o.levels = 4;
  o.max_points = 100000;
  o.min_angular_step_rad = o.max_angular_step_rad = 0.01;
  const SearchWindow window{0.3, 0.05};
  const double radius_m = 0.15;
  auto runner_up_share = [&](const testing::World& world, const SE2& world_T_ref,
                             const SE2& truth) {
    const auto ref = PointsOf(testing::Cast(world, world_T_ref, {}, 7));
    const auto cur = PointsOf(testing::Cast(world, world_T_ref * truth, {}, 8));
    const SE2 guess = truth * SE2(0.05, -0.05, 0.02);
    Point2 lo, hi;
    SearchRegion(cur, guess, window, &lo, &hi);
    const BranchBoundMatcher m(ref, lo, hi, o);
    const BranchBoundResult best = m.Match(cur, guess, window, 0.0);
    EXPECT_TRUE(best.found);
    const Point2 peak = best.pose.translation();
    const BranchBoundResult second = m.Match(cur, guess, window, 0.0, &peak, radius_m);
    EXPECT_TRUE(second.found);
    EXPECT_GT((second.pose.translation() - peak).Norm(), radius_m);
    // The exhaustive optimum outside the disc, on the same grid.
    double outside = 0.0;
    for (double a = -0.05; a <= 0.05 + 1e-9; a += 0.01) {
      for (double y = -0.3; y <= 0.3 + 1e-9; y += 0.05) {
        for (double x = -0.3; x <= 0.3 + 1e-9; x += 0.05) {
          const SE2 pose(guess.x() + x, guess.y() + y, guess.theta() + a);
          if ((pose.translation() - peak).Norm() <= radius_m) continue;
          outside = std::max(outside, m.Score(cur, pose));
        }
      }
    }
    EXPECT_NEAR(second.score, outside, 1e-9);
    return second.score / best.score;
  };
  EXPECT_LT(runner_up_share(testing::RoomWithBoxes(), SE2(0.3, -0.4, -0.2), SE2(0.4, -0.2, 0.1)),
            0.8);
  EXPECT_GT(runner_up_share(testing::Corridor(), SE2(0.0, 0.0, 0.0), SE2(0.4, 0.1, 0.05)), 0.95);
}

}  // namespace
}  // namespace manifold::matching

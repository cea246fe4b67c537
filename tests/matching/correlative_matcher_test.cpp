#include "matching/correlative_matcher.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "matching/weighted_scan_matcher.h"
#include "support/synthetic_world.h"

namespace manifold::matching {
namespace {

using geometry::SE2;

constexpr double kDeg = std::numbers::pi / 180.0;

bool Within(const SE2& a, const SE2& b, double tol_m, double tol_rad) {
  return std::hypot(a.x() - b.x(), a.y() - b.y()) < tol_m &&
         std::abs(geometry::AngleDiff(a.theta(), b.theta())) < tol_rad;
}

// Guesses 0.6 m and 30 degrees off, beyond WSM's basin: the coarse search brings every one
// back to within 1 cm and 0.2 degrees, where WSM alone fails or lands elsewhere on some.
TEST(CorrelativeMatcherTest, RecoversFromLargeJumpsWhereWsmAloneDoesNot) {
  const testing::World world = testing::RoomWithBoxes();
  const SE2 world_T_ref(0.4, 0.2, 0.3), truth(0.2, -0.1, 0.06);
  const WeightedScanMatcher wsm;
  const PreparedScan ref = wsm.Prepare(testing::Cast(world, world_T_ref, {}, 1));
  const PreparedScan cur = wsm.Prepare(testing::Cast(world, world_T_ref * truth, {}, 2));
  const CorrelativeMatcher correlative;
  int wsm_good = 0;
  for (int k = 0; k < 8; ++k) {
    const double a = k * std::numbers::pi / 4.0;
    const SE2 guess = truth * SE2(0.6 * std::cos(a), 0.6 * std::sin(a), (k % 2 ? 30 : -30) * kDeg);
    const MatchResult alone = wsm.Match(ref, cur, guess);
    wsm_good += alone.ok() && Within(alone.reference_T_current, truth, 0.01, 0.2 * kDeg);
    const MatchResult r = correlative.Match(ref, cur, guess);
    ASSERT_TRUE(r.ok()) << ToString(r.status) << " k=" << k;
    EXPECT_TRUE(Within(r.reference_T_current, truth, 0.01, 0.2 * kDeg)) << "k=" << k;
  }
  EXPECT_LT(wsm_good, 8);  // the coarse search is what made the difference
}

TEST(CorrelativeMatcherTest, SearchStaysAtGuessForEmptyScans) {
  const PreparedScan empty;
  const SE2 guess(1.0, 2.0, 0.5);
  const SE2 s = CorrelativeMatcher().Search(empty, empty, guess);
  EXPECT_NEAR(s.x(), 1.0, 1e-12);
  EXPECT_NEAR(s.theta(), 0.5, 1e-12);
  EXPECT_FALSE(CorrelativeMatcher().Match(empty, empty, guess).ok());
}

}  // namespace
}  // namespace manifold::matching

#include "scan/no_echo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace manifold::scan {
namespace {

// Scans of a hall: beam i reads a smooth wall between 2 m and far_m (range noise), except that
// `placeholder_every`-th beams read `placeholder` (no echo) and beam 180 always reads `dummy`.
std::vector<LaserScan> Hall(float placeholder, int placeholder_every, float dummy,
                            std::uint64_t seed, double far_m = 45.0) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::uniform_real_distribution<double> phase(0.0, 6.28);
  std::vector<LaserScan> out;
  for (int k = 0; k < 400; ++k) {
    LaserScan s;
    s.angle_min_rad = -std::numbers::pi / 2;
    s.angle_increment_rad = std::numbers::pi / 180.0;
    s.range_max_m = 80.0;
    const double p = phase(rng);
    for (int i = 0; i < 181; ++i) {
      double r = 0.5 * (far_m + 2.0) + 0.5 * (far_m - 2.0) * std::sin(0.05 * i + p) + noise(rng);
      if (placeholder_every > 0 && (i + k) % placeholder_every == 0) r = placeholder;
      if (i == 180 && dummy > 0.0f) r = dummy;
      s.ranges_m.push_back(static_cast<float>(std::round(r * 100.0) / 100.0));
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<const LaserScan*> Pointers(const std::vector<LaserScan>& scans) {
  std::vector<const LaserScan*> out;
  for (const auto& s : scans) out.push_back(&s);
  return out;
}

TEST(NoEcho, FindsARepeatedPlaceholderAboveTheRealReturns) {
  const auto scans = Hall(51.15f, 40, 0.0f, 1);
  const NoEchoPlaceholders found = FindNoEchoPlaceholders(Pointers(scans));
  ASSERT_TRUE(found.threshold_m.has_value());
  EXPECT_NEAR(*found.threshold_m, 51.15, 0.01);
  // Every 40th beam of 400 x 181: about 1810 readings, and none of the real ones (<= 45.1 m).
  EXPECT_GT(found.readings, 1700u);
  EXPECT_LT(found.readings, 1900u);
}

TEST(NoEcho, ADummyBeamBelowThePlaceholderLowersTheThreshold) {
  // As in acapulco: beam 180 reads exactly 50.00 in every scan, no echo reads 51.15.
  const auto scans = Hall(51.15f, 40, 50.0f, 2);
  const NoEchoPlaceholders found = FindNoEchoPlaceholders(Pointers(scans));
  ASSERT_TRUE(found.threshold_m.has_value());
  EXPECT_NEAR(*found.threshold_m, 50.0, 0.01);
  ASSERT_EQ(found.values_m.size(), 2u);
  EXPECT_NEAR(found.values_m[1], 51.15, 0.005);
}

TEST(NoEcho, SmoothRangesWithoutPlaceholdersGiveNone) {
  const auto scans = Hall(0.0f, 0, 0.0f, 3);
  EXPECT_FALSE(FindNoEchoPlaceholders(Pointers(scans)).threshold_m.has_value());
}

TEST(NoEcho, CoarselyPrintedRangesAreNotMistakenForSpikes) {
  auto scans = Hall(0.0f, 0, 0.0f, 4);
  for (auto& s : scans) {
    for (auto& r : s.ranges_m) r = static_cast<float>(std::round(r * 10.0) / 10.0);  // 0.1 m
  }
  EXPECT_FALSE(FindNoEchoPlaceholders(Pointers(scans)).threshold_m.has_value());
}

TEST(NoEcho, MarkedReadingsAreNoLongerUsable) {
  auto scans = Hall(32.76f, 30, 0.0f, 5, 30.0);  // a laser whose returns end at 30 m
  const NoEchoPlaceholders found = FindNoEchoPlaceholders(Pointers(scans));
  ASSERT_TRUE(found.threshold_m.has_value());
  LaserScan& s = scans.front();
  std::size_t placeholders = 0, usable_placeholders = 0, usable_before = CountValid(s);
  for (std::size_t i = 0; i < s.ranges_m.size(); ++i) placeholders += s.ranges_m[i] == 32.76f;
  MarkNoEcho(s, *found.threshold_m);
  for (std::size_t i = 0; i < s.ranges_m.size(); ++i) {
    usable_placeholders += s.ranges_m[i] == 32.76f && Usable(s, i, {});
  }
  EXPECT_GT(placeholders, 0u);
  EXPECT_EQ(usable_placeholders, 0u);
  EXPECT_LT(CountValid(s), usable_before);
  EXPECT_GT(CountValid(s), usable_before * 9 / 10);  // every real return stays
}

}  // namespace
}  // namespace manifold::scan

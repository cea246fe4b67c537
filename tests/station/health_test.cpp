#include "station/health.h"

#include <gtest/gtest.h>

namespace manifold::station {
namespace {

HealthInputs Good() {
  HealthInputs in;
  in.scans = 1000;
  in.failed_matches = 20;  // 2%
  in.tracks = 2;
  in.components = 2;
  in.distance_m = 400.0;
  in.closure_candidates = 50;
  in.closures_accepted = 30;
  return in;
}

TEST(Health, AGoodRunHasNoWarningAndItsFiguresAreSaid) {
  const Health h = AssessHealth(Good());
  EXPECT_TRUE(h.warnings.empty());
  EXPECT_NEAR(h.failed_share, 0.02, 1e-12);
  EXPECT_EQ(h.new_components, 0u);
  EXPECT_EQ(h.closures_accepted, 30u);
  EXPECT_EQ(h.closures_rejected, 20u);
  const std::string yaml = HealthYaml(h);
  EXPECT_NE(yaml.find("health:\n  failed_match_share: 0.0200\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("  closures_rejected: 20\n"), std::string::npos) << yaml;
}

TEST(Health, ManyFailedMatchesWarn) {
  HealthInputs in = Good();
  in.failed_matches = 60;  // 6%
  const Health h = AssessHealth(in);
  ASSERT_EQ(h.warnings.size(), 1u);
  EXPECT_EQ(h.warnings[0].rfind("WARNING: 6.0% of the scans failed to match", 0), 0u)
      << h.warnings[0];
}

TEST(Health, AMapInPiecesWarnsPerDistanceDriven) {
  HealthInputs in = Good();
  in.components = 6;  // 4 new in 400 m: 1 per 100 m, at the limit
  EXPECT_TRUE(AssessHealth(in).warnings.empty());
  in.components = 7;  // 5 in 400 m
  const Health h = AssessHealth(in);
  ASSERT_EQ(h.warnings.size(), 1u);
  EXPECT_NE(h.warnings[0].find("5 more pieces"), std::string::npos) << h.warnings[0];
  in.distance_m = 30.0;  // a short run: counted as 100 m
  in.components = 3;
  EXPECT_TRUE(AssessHealth(in).warnings.empty());
}

}  // namespace
}  // namespace manifold::station

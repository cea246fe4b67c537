// The rules for a degenerate match's weak direction (slam/scan_to_map.h): the prior's pose
// stands there, and so does the prior's uncertainty; a nearly degenerate one moves in part.
#include "slam/scan_to_map.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>

namespace manifold::slam {
namespace {

using geometry::SE2;

// A corridor along x: the matcher widened its x variance to 1 m^2; y and theta are well known
// and correlated with each other, and x carries a little correlation with y.
matching::MatchResult CorridorMatch() {
  matching::MatchResult m;
  m.status = matching::MatchStatus::kOk;
  m.reference_T_current = SE2(0.9, 0.02, 0.01);
  m.covariance << 1.0, 1e-3, 0.0,  //
      1e-3, 1e-4, 1e-5,            //
      0.0, 1e-5, 1e-5;
  m.quality.degenerate_directions = 1;
  m.quality.degenerate_direction = Eigen::Vector3d(1.0, 0.0, 0.0);
  return m;
}

TEST(ScanToMap, AlongTheWeakDirectionThePriorsPoseStands) {
  matching::MatchResult m = CorridorMatch();
  KeepPriorAlongWeakDirection(m, SE2(0.5, 0.0, 0.0), 1.0);
  EXPECT_NEAR(m.reference_T_current.x(), 0.5, 1e-12);    // the prior's
  EXPECT_NEAR(m.reference_T_current.y(), 0.02, 1e-12);   // the match's
  EXPECT_NEAR(m.reference_T_current.theta(), 0.01, 1e-12);
}

TEST(ScanToMap, AlongTheWeakDirectionThePriorsVarianceStands) {
  matching::MatchResult m = CorridorMatch();
  Eigen::Matrix3d prior = Eigen::Matrix3d::Zero();
  prior.diagonal() << 0.07 * 0.07, 0.07 * 0.07, 0.03 * 0.03;
  PriorCovarianceAlongWeakDirection(m, prior, 1.0);
  EXPECT_NEAR(m.covariance(0, 0), 0.07 * 0.07, 1e-12);  // the prior's, not the widened 1 m^2
  EXPECT_NEAR(m.covariance(0, 1), 0.0, 1e-15);          // nothing left correlated with it
  EXPECT_NEAR(m.covariance(1, 0), 0.0, 1e-15);
  EXPECT_NEAR(m.covariance(0, 2), 0.0, 1e-15);
  EXPECT_NEAR(m.covariance(1, 1), 1e-4, 1e-15);  // across it, the match's
  EXPECT_NEAR(m.covariance(1, 2), 1e-5, 1e-15);
  EXPECT_NEAR(m.covariance(2, 2), 1e-5, 1e-15);
}

// The weak direction lives in (x, y, L theta): a weak rotation (a round room) takes the prior's
// rotation variance, whatever L.
TEST(ScanToMap, AWeakRotationTakesThePriorsRotationVariance) {
  matching::MatchResult m;
  m.status = matching::MatchStatus::kOk;
  m.covariance = Eigen::Vector3d(1e-4, 1e-4, 0.25).asDiagonal();
  m.quality.degenerate_directions = 1;
  m.quality.degenerate_direction = Eigen::Vector3d(0.0, 0.0, 1.0);
  Eigen::Matrix3d prior = Eigen::Vector3d(0.01, 0.01, 4e-4).asDiagonal();
  PriorCovarianceAlongWeakDirection(m, prior, 2.0);
  EXPECT_NEAR(m.covariance(2, 2), 4e-4, 1e-15);
  EXPECT_NEAR(m.covariance(0, 0), 1e-4, 1e-15);
  EXPECT_NEAR(m.covariance(1, 1), 1e-4, 1e-15);
}

// A match with no weak direction is left as it is.
TEST(ScanToMap, AWellConstrainedMatchKeepsItsCovariance) {
  matching::MatchResult m = CorridorMatch();
  m.quality.degenerate_directions = 0;
  m.quality.degenerate_direction = Eigen::Vector3d::Zero();
  const Eigen::Matrix3d before = m.covariance;
  PriorCovarianceAlongWeakDirection(m, Eigen::Matrix3d::Identity(), 1.0);
  EXPECT_EQ(m.covariance, before);
}

// Nearly degenerate: the weakest direction (x here) moves from the prior by the share
// log10(ratio / threshold) of what the match found, over one decade above the threshold.
matching::MatchResult NearlyDegenerate(double ratio) {
  matching::MatchResult m = CorridorMatch();
  m.quality.degenerate_directions = 0;
  m.quality.degenerate_direction = Eigen::Vector3d::Zero();
  m.quality.information_eigenvalues = Eigen::Vector3d(ratio * 1e6, 2e5, 1e6);
  m.quality.information_eigenvectors = Eigen::Matrix3d::Identity();  // x is the weakest
  return m;
}

TEST(ScanToMap, ANearlyDegenerateMatchMovesFromThePriorInPart) {
  const double threshold = 1e-3;
  const SE2 prior(0.5, 0.0, 0.0);  // the match says x = 0.9
  auto x_after = [&](double ratio, bool* moved) {
    matching::MatchResult m = NearlyDegenerate(ratio);
    *moved = ShrinkTowardsPriorAlongWeakest(m, prior, threshold, 1.0, 1.0);
    EXPECT_NEAR(m.reference_T_current.y(), 0.02, 1e-12);  // the other directions: the match's
    EXPECT_NEAR(m.reference_T_current.theta(), 0.01, 1e-12);
    return m.reference_T_current.x();
  };
  bool moved = false;
  EXPECT_NEAR(x_after(threshold, &moved), 0.5, 1e-12);  // at the threshold: the prior's
  EXPECT_TRUE(moved);
  EXPECT_NEAR(x_after(threshold * std::sqrt(10.0), &moved), 0.7, 1e-12);  // half a decade: half
  EXPECT_NEAR(x_after(threshold * 10.0, &moved), 0.9, 1e-12);  // a decade above: the match's
  EXPECT_FALSE(moved);
  // A degenerate match is KeepPriorAlongWeakDirection's; a failed one is left alone.
  matching::MatchResult degenerate = CorridorMatch();
  EXPECT_FALSE(ShrinkTowardsPriorAlongWeakest(degenerate, prior, threshold, 1.0, 1.0));
  matching::MatchResult failed = NearlyDegenerate(threshold);
  failed.status = matching::MatchStatus::kDiverged;
  EXPECT_FALSE(ShrinkTowardsPriorAlongWeakest(failed, prior, threshold, 1.0, 1.0));
  EXPECT_NEAR(failed.reference_T_current.x(), 0.9, 1e-12);
}

}  // namespace
}  // namespace manifold::slam

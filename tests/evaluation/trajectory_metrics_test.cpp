#include "evaluation/trajectory_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace manifold::evaluation {
namespace {

using geometry::SE2;
constexpr double kDeg = 180.0 / std::numbers::pi;

std::vector<TimedPose> Line(int n) {
  std::vector<TimedPose> out;
  for (int i = 0; i < n; ++i) out.push_back({10.0 + i, SE2(i * 1.0, 0.0, 0.0)});
  return out;
}

TEST(Evaluation, MeanStdUsesTheSampleDeviation) {
  const MeanStd s = ComputeMeanStd({0.1, 0.3});
  EXPECT_NEAR(s.mean, 0.2, 1e-12);
  EXPECT_NEAR(s.std, std::sqrt(0.02), 1e-12);
  EXPECT_NEAR(ComputeMeanStd({5.0}).std, 0.0, 1e-12);
  EXPECT_NEAR(ComputeMeanStd({}).mean, 0.0, 1e-12);
}

TEST(Evaluation, PerfectTrajectoryHasZeroErrorInBothForms) {
  std::mt19937 rng(3);
  std::normal_distribution<double> step(0.0, 0.5);
  std::vector<TimedPose> traj;
  SE2 pose;
  for (int i = 0; i < 50; ++i) {
    pose = pose * SE2(0.5 + std::abs(step(rng)), step(rng), step(rng));
    traj.push_back({100.0 + 0.5 * i, pose});
  }
  std::vector<PoseRelation> rels;
  for (int i = 0; i + 7 < 50; i += 3) {
    rels.push_back({traj[i + 7].timestamp_s, traj[i].timestamp_s,
                    geometry::Between(traj[i + 7].pose, traj[i].pose)});
  }
  const RelationsResult r = EvaluateRelations(traj, rels);
  EXPECT_EQ(r.used, rels.size());
  EXPECT_EQ(r.skipped, 0u);
  EXPECT_NEAR(r.kummerle.trans_m.mean, 0.0, 1e-9);
  EXPECT_NEAR(r.kummerle.rot_deg.mean, 0.0, 1e-9);
  EXPECT_NEAR(r.cartographer.trans_m.mean, 0.0, 1e-9);
  EXPECT_NEAR(r.cartographer.rot_sq_deg2.mean, 0.0, 1e-9);
}

TEST(Evaluation, PureRotationErrorSeparatesTheTwoForms) {
  // Estimated δ = (1, 0, 0); reference δ = (1, 0, 0.1 rad).
  const auto traj = Line(2);
  const RelationsResult r = EvaluateRelations(traj, {{10.0, 11.0, SE2(1.0, 0.0, 0.1)}});
  ASSERT_EQ(r.used, 1u);
  EXPECT_NEAR(r.kummerle.rot_deg.mean, 0.1 * kDeg, 1e-9);
  EXPECT_NEAR(r.cartographer.rot_deg.mean, 0.1 * kDeg, 1e-9);
  EXPECT_NEAR(r.kummerle.rot_sq_deg2.mean, std::pow(0.1 * kDeg, 2), 1e-9);
  // Kümmerle: |t_est − t_ref| = 0. Cartographer: |t_est − R(Δθ) t_ref| = 2 sin(0.05).
  EXPECT_NEAR(r.kummerle.trans_m.mean, 0.0, 1e-12);
  EXPECT_NEAR(r.cartographer.trans_m.mean, 2.0 * std::sin(0.05), 1e-12);
  EXPECT_NEAR(r.cartographer.trans_sq_m2.mean, 4.0 * std::pow(std::sin(0.05), 2), 1e-12);
}

TEST(Evaluation, TranslationErrorsGiveMeanAndStdOfAbsoluteAndSquared) {
  // Along x: δ_est = (1, 0, 0) and (2, 0, 0); references short by 0.1 and 0.3 m.
  const auto traj = Line(3);
  const std::vector<PoseRelation> rels = {{10.0, 11.0, SE2(0.9, 0.0, 0.0)},
                                          {10.0, 12.0, SE2(2.0, 0.3, 0.0)}};
  const RelationsResult r = EvaluateRelations(traj, rels);
  ASSERT_EQ(r.used, 2u);
  for (const RelationErrorStats* s : {&r.kummerle, &r.cartographer}) {
    EXPECT_NEAR(s->trans_m.mean, 0.2, 1e-12);
    EXPECT_NEAR(s->trans_m.std, std::sqrt(0.02), 1e-12);
    EXPECT_NEAR(s->trans_sq_m2.mean, 0.05, 1e-12);
    EXPECT_NEAR(s->trans_sq_m2.std, std::sqrt(2 * 0.04 * 0.04), 1e-12);
    EXPECT_NEAR(s->rot_deg.mean, 0.0, 1e-12);
  }
}

TEST(Evaluation, StampsMatchWithinTheToleranceOnly) {
  std::vector<TimedPose> traj = Line(4);
  std::swap(traj[0], traj[3]);                                                   // unsorted input
  const std::vector<PoseRelation> rels = {{10.05, 11.0, SE2(1.0, 0.0, 0.0)},     // used
                                          {10.0, 12.15, SE2(2.0, 0.0, 0.0)},     // skipped
                                          {9.0, 10.0, SE2(1.0, 0.0, 0.0)},       // skipped
                                          {12.96, 10.96, SE2(-2.0, 0.0, 0.0)}};  // used
  const RelationsResult r = EvaluateRelations(traj, rels, {.max_time_diff_s = 0.1});
  EXPECT_EQ(r.used, 2u);
  EXPECT_EQ(r.skipped, 2u);
  EXPECT_NEAR(r.kummerle.trans_m.mean, 0.0, 1e-12);
  const std::vector<TimedPose> sorted = Line(4);
  const TimedPose* p = FindNearest(sorted, 11.6, 0.5);
  ASSERT_NE(p, nullptr);
  EXPECT_NEAR(p->timestamp_s, 12.0, 1e-12);
  EXPECT_EQ(FindNearest(sorted, 11.5, 0.4), nullptr);
}

TEST(Evaluation, RelationErrorsDoNotDependOnTheTrajectoryFrame) {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<TimedPose> truth, est, moved;
  SE2 pose;
  for (int i = 0; i < 30; ++i) {
    pose = pose * SE2(1.0, 0.0, 0.2);
    truth.push_back({1.0 * i, pose});
    est.push_back({1.0 * i, pose * SE2(noise(rng), noise(rng), noise(rng))});
  }
  const SE2 world(5.0, -3.0, 1.0);
  for (const auto& p : est) moved.push_back({p.timestamp_s, world * p.pose});
  std::vector<PoseRelation> rels;
  for (int i = 0; i + 4 < 30; ++i) {
    rels.push_back({truth[i].timestamp_s, truth[i + 4].timestamp_s,
                    geometry::Between(truth[i].pose, truth[i + 4].pose)});
  }
  const RelationsResult a = EvaluateRelations(est, rels), b = EvaluateRelations(moved, rels);
  EXPECT_GT(a.kummerle.trans_m.mean, 0.01);
  EXPECT_NEAR(a.kummerle.trans_m.mean, b.kummerle.trans_m.mean, 1e-9);
  EXPECT_NEAR(a.cartographer.trans_m.mean, b.cartographer.trans_m.mean, 1e-9);
  EXPECT_NEAR(a.kummerle.rot_deg.std, b.kummerle.rot_deg.std, 1e-9);
}

TEST(Evaluation, ComparePosesReportsAteAndRecoversARigidOffset) {
  std::vector<TimedPose> reference, estimate;
  const SE2 offset(2.0, 1.0, 0.3);  // the estimate lives in a rotated, shifted frame
  for (int i = 0; i < 40; ++i) {
    const SE2 p(std::cos(0.2 * i) * 5.0, std::sin(0.3 * i) * 3.0, 0.1 * i);
    reference.push_back({1.0 * i, p});
    if (i != 7) estimate.push_back({1.0 * i + 0.02, offset * p});
  }
  const PoseAgreement raw = ComparePoses(estimate, reference);
  EXPECT_EQ(raw.matched, 39u);
  EXPECT_EQ(raw.unmatched, 1u);
  EXPECT_GT(raw.ate_rmse_m, 1.0);
  EXPECT_NEAR(raw.rot_rmse_deg, 0.3 * kDeg, 1e-9);
  const PoseAgreement aligned = ComparePoses(estimate, reference, {.align = true});
  EXPECT_NEAR(aligned.ate_rmse_m, 0.0, 1e-9);
  EXPECT_NEAR(aligned.ate_max_m, 0.0, 1e-9);
  EXPECT_NEAR(aligned.rot_rmse_deg, 0.0, 1e-7);
  const SE2 expected = offset.Inverse();
  EXPECT_NEAR(aligned.reference_T_estimate.x(), expected.x(), 1e-9);
  EXPECT_NEAR(aligned.reference_T_estimate.y(), expected.y(), 1e-9);
  EXPECT_NEAR(aligned.reference_T_estimate.theta(), expected.theta(), 1e-9);
}

TEST(Evaluation, AteOfAKnownShiftIsItsLength) {
  std::vector<TimedPose> reference = Line(5), estimate;
  for (const auto& p : reference) estimate.push_back({p.timestamp_s, SE2(0.3, 0.4, 0.0) * p.pose});
  const PoseAgreement r = ComparePoses(estimate, reference);
  EXPECT_NEAR(r.ate_rmse_m, 0.5, 1e-12);
  EXPECT_NEAR(r.ate_mean_m, 0.5, 1e-12);
}

}  // namespace
}  // namespace manifold::evaluation

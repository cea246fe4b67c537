#include "evaluation/landmark_score.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "io/atomic_file.h"
#include "support/files.h"

namespace manifold::evaluation {
namespace {

io::LandmarkRow Row(LandmarkType type, std::int64_t id, double x, double y) {
  return {type == LandmarkType::kVictim ? "victim" : "rfid", id, {x, y}};
}

// The office world's first six victims and tags (maps/office/world.yaml).
std::vector<io::LandmarkRow> Truth() {
  const double v[6][2] = {{36.32, 3.77}, {10.75, 26.80}, {24.77, 25.64},
                          {16.57, 8.55}, {23.66, 6.07},  {35.18, 9.33}};
  const double t[6][2] = {{27.99, 22.41}, {32.49, 17.88}, {11.68, 5.26},
                          {20.32, 1.54},  {38.29, 1.10},  {6.69, 21.70}};
  std::vector<io::LandmarkRow> out;
  for (int i = 0; i < 6; ++i) {
    out.push_back(Row(LandmarkType::kVictim, i + 1, v[i][0], v[i][1]));
    out.push_back(Row(LandmarkType::kRfid, i + 1, t[i][0], t[i][1]));
  }
  return out;
}

TEST(LandmarkScore, RecoversTheRmsOfKnownErrors) {
  const auto truth = Truth();
  std::mt19937 rng(14);
  std::normal_distribution<double> noise(0.0, 0.08);
  std::vector<io::LandmarkRow> est;
  double victim_sq = 0.0, tag_sq = 0.0;
  for (const auto& t : truth) {
    io::LandmarkRow e = t;
    e.id += t.type == "victim" ? 100 : 0;  // the team's own victim numbers
    e.world_p = e.world_p + geometry::Point2{noise(rng), noise(rng)};
    (t.type == "victim" ? victim_sq : tag_sq) += (e.world_p - t.world_p).SquaredNorm();
    est.push_back(e);
  }
  const LandmarkScore s = ScoreLandmarks(est, truth);
  EXPECT_EQ(s.victims.found, 6u);
  EXPECT_EQ(s.victims.missed, 0u);
  EXPECT_EQ(s.victims.false_reports, 0u);
  EXPECT_NEAR(s.victims.rms_m, std::sqrt(victim_sq / 6.0), 1e-12);
  EXPECT_EQ(s.tags.found, 6u);
  EXPECT_NEAR(s.tags.rms_m, std::sqrt(tag_sq / 6.0), 1e-12);
  for (const auto& p : s.victims.pairs) EXPECT_EQ(p.estimate.id, p.truth.id + 100);
}

TEST(LandmarkScore, CountsMissedAndFalseReports) {
  const auto truth = Truth();
  std::vector<io::LandmarkRow> est = {
      Row(LandmarkType::kVictim, 1, 36.52, 3.77),   // victim 1, 0.2 m off
      Row(LandmarkType::kVictim, 2, 13.30, 26.80),  // 2.55 m from victim 2: false
      Row(LandmarkType::kVictim, 3, 24.77, 25.64),  // exact
      Row(LandmarkType::kVictim, 4, 24.87, 25.64),  // a second report of victim 3: false
      Row(LandmarkType::kRfid, 3, 11.68, 5.56),     // tag 3, 0.3 m off
      Row(LandmarkType::kRfid, 99, 0.0, 0.0)};      // no such tag
  const LandmarkScore s = ScoreLandmarks(est, truth);
  EXPECT_EQ(s.victims.found, 2u);
  EXPECT_EQ(s.victims.missed, 4u);
  EXPECT_EQ(s.victims.false_reports, 2u);
  EXPECT_NEAR(s.victims.rms_m, std::sqrt(0.2 * 0.2 / 2.0), 1e-9);
  EXPECT_NEAR(s.victims.max_m, 0.2, 1e-9);
  ASSERT_EQ(s.victims.false_ids.size(), 2u);
  EXPECT_EQ(s.victims.false_ids[0].id, 2);
  EXPECT_EQ(s.victims.false_ids[1].id, 4);
  EXPECT_EQ(s.tags.found, 1u);
  EXPECT_EQ(s.tags.missed, 5u);
  EXPECT_EQ(s.tags.false_reports, 1u);
  EXPECT_NEAR(s.tags.rms_m, 0.3, 1e-9);
}

TEST(LandmarkScore, VictimsByIdPairHoweverFar) {
  const auto truth = Truth();
  const std::vector<io::LandmarkRow> est = {Row(LandmarkType::kVictim, 2, 13.75, 26.80),
                                            Row(LandmarkType::kVictim, 77, 10.75, 26.80)};
  LandmarkScoreOptions by_id;
  by_id.match_victims_by_id = true;
  const LandmarkScore s = ScoreLandmarks(est, truth, by_id);
  EXPECT_EQ(s.victims.found, 1u);
  EXPECT_NEAR(s.victims.rms_m, 3.0, 1e-9);
  EXPECT_EQ(s.victims.false_reports, 1u);
  // By position, the exact one pairs and the far one is false.
  const LandmarkScore p = ScoreLandmarks(est, truth);
  EXPECT_EQ(p.victims.found, 1u);
  EXPECT_NEAR(p.victims.rms_m, 0.0, 1e-9);
}

TEST(LandmarkScore, NothingReportedHasNoErrorFigureAndTheTableSaysSo) {
  const LandmarkScore s = ScoreLandmarks({}, Truth());
  EXPECT_EQ(s.victims.missed, 6u);
  EXPECT_TRUE(s.victims.pairs.empty());
  const std::string table = FormatLandmarkScore(s);
  EXPECT_NE(table.find("victims"), std::string::npos);
  EXPECT_NE(table.find("tags"), std::string::npos);
  // No pair: the error columns say "-", not a perfect 0.000.
  EXPECT_EQ(table.find("0.000"), std::string::npos) << table;
  EXPECT_NE(table.find("      -       -"), std::string::npos) << table;
}

TEST(LandmarkScore, ReadsBothFiles) {
  const auto dir = manifold::testing::FreshTestDir("landmark_score");
  const std::string est = (dir / "est.csv").string(), truth = (dir / "truth.csv").string();
  ASSERT_TRUE(io::WriteFileAtomically(est, "type,id,x,y\nrfid,1,1.1,2.0\nvictim,5,4.0,4.0\n"));
  ASSERT_TRUE(io::WriteFileAtomically(truth, "type,id,x,y\nrfid,1,1.0,2.0\nvictim,1,4.0,4.5\n"));
  const auto s = ScoreLandmarkFiles(est, truth);
  ASSERT_TRUE(s.ok()) << s.error().Message();
  EXPECT_NEAR(s->tags.rms_m, 0.1, 1e-9);
  EXPECT_NEAR(s->victims.rms_m, 0.5, 1e-9);
  EXPECT_FALSE(ScoreLandmarkFiles(est, (dir / "none.csv").string()).ok());
}

}  // namespace
}  // namespace manifold::evaluation

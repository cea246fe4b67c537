#include "io/carmen_profile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace manifold::io {
namespace {

namespace fs = std::filesystem;
using geometry::SE2;

std::string WriteText(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(::testing::TempDir()) / "manifold_carmen_profile_test";
  fs::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string Pose(const SE2& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.6f %.6f %.6f", p.x(), p.y(), p.theta());
  return buf;
}

std::string Flaser(const SE2& pose, double t) {
  std::string line = "FLASER 181";
  for (int i = 0; i < 181; ++i) line += i % 9 == 0 ? " 51.15" : " 4.25";
  char buf[64];
  std::snprintf(buf, sizeof buf, " %.6f nohost %.6f\n", t, t);
  return line + " " + Pose(pose) + " " + Pose(pose) + buf;
}

std::string Odom(const SE2& pose, double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, " 0 0 0 %.6f nohost %.6f\n", t, t);
  return "ODOM " + Pose(pose) + buf;
}

// A GMapping-corrected log of a robot driving 1 m per scan along x: the corrected pose of scan
// k is (k, 0.1 k, 0); its raw odometry runs 5 % long and 0.01 rad per step off. After each scan
// an ODOM record repeats the corrected pose; its stamp is 0 except after every third scan.
// time(k) gives the scans' stamps.
template <typename Time>
std::string CorrectedLog(int scans, Time time) {
  std::string text = "# synthetic corrected log\n";
  SE2 raw;
  for (int k = 0; k < scans; ++k) {
    const SE2 corrected(k, 0.1 * k, 0.0);
    if (k > 0) {
      // Raw odometry from the previous corrected pose, in two records.
      const SE2 prev(k - 1, 0.1 * (k - 1), 0.0);
      const SE2 step = geometry::Between(prev, corrected);
      const SE2 wrong(step.x() * 1.05, step.y() * 1.05, step.theta() + 0.01);
      raw = prev * SE2(0.5 * wrong.x(), 0.5 * wrong.y(), 0.5 * wrong.theta());
      text += Odom(raw, time(k) - 0.5);
      raw = prev * wrong;
      text += Odom(raw, time(k) - 0.1);
    }
    text += Flaser(corrected, time(k));
    text += Odom(corrected, k % 3 == 0 ? time(k) : 0.0);  // the reset, usually stamped 0
  }
  return text;
}

TEST(CarmenProfile, ChainsRawOdometryPastEveryGmappingResetWhateverItsStamp) {
  auto log = ReadCarmenLog(WriteText("reset.log", CorrectedLog(12, [](int k) { return 2.0 * k + 1; })));
  ASSERT_TRUE(log.ok());
  bool resets = false;
  const auto odom = ScanOdometry(*log, &resets);
  EXPECT_TRUE(resets);
  ASSERT_EQ(odom.size(), 12u);
  ASSERT_FALSE(odom[0].has_value());  // no odometry before the first scan
  for (int k = 2; k < 12; ++k) {
    ASSERT_TRUE(odom[k] && odom[k - 1]);
    // Each increment is the raw odometry's, never the jump back to the corrected pose.
    const SE2 d = geometry::Between(*odom[k - 1], *odom[k]);
    EXPECT_NEAR(d.translation().Norm(), 1.05 * std::hypot(1.0, 0.1), 1e-5) << k;
    EXPECT_NEAR(d.theta(), 0.01, 1e-5) << k;
  }
  const CarmenProfile p = MeasureCarmenLog(*log);
  EXPECT_TRUE(p.real_odometry);
  EXPECT_EQ(p.odometry, OdometrySource::kOdomRecords);
  EXPECT_NEAR(p.median_step_m, 1.05 * std::hypot(1.0, 0.1), 1e-4);
  EXPECT_EQ(p.times, TimeQuality::kUsable);
  EXPECT_NEAR(p.duration_s, 22.0, 1e-6);
  ASSERT_TRUE(p.no_echo.threshold_m.has_value());
  EXPECT_NEAR(*p.no_echo.threshold_m, 51.15, 0.01);
  EXPECT_NE(Describe(p).find("no echo >= 51.1"), std::string::npos) << Describe(p);
}

TEST(CarmenProfile, ZeroAndConstantStampsAreUnusableAndDoNotResetTheOdometry) {
  for (double stamp : {0.0, 1.13486e+09}) {
    SCOPED_TRACE(stamp);
    auto log = ReadCarmenLog(WriteText("flat.log", CorrectedLog(12, [&](int) { return stamp; })));
    ASSERT_TRUE(log.ok());
    const CarmenProfile p = MeasureCarmenLog(*log);
    EXPECT_EQ(p.times, stamp == 0.0 ? TimeQuality::kZero : TimeQuality::kConstant);
    EXPECT_DOUBLE_EQ(p.duration_s, 0.0);
    EXPECT_TRUE(p.real_odometry);
    EXPECT_NEAR(p.median_step_m, 1.05 * std::hypot(1.0, 0.1), 1e-4);  // still the raw odometry
    EXPECT_NE(Describe(p).find("scan order used"), std::string::npos) << Describe(p);
  }
}

TEST(CarmenProfile, ClassifiesStamps) {
  EXPECT_EQ(ClassifyTimes({0.1, 0.3, 0.5, 0.45, 0.7, 0.9, 1.1, 1.3, 1.5, 1.7, 1.9}),
            TimeQuality::kUsable);  // one step back in ten is jitter
  EXPECT_EQ(ClassifyTimes({0, 0, 0, 0}), TimeQuality::kZero);
  EXPECT_EQ(ClassifyTimes({5, 5, 5, 6, 6, 6}), TimeQuality::kConstant);
  EXPECT_EQ(ClassifyTimes({1.0, 2.0, 4294967295.0, 3.0}), TimeQuality::kWrapped);
  EXPECT_EQ(ClassifyTimes({3.0, 2.0, 1.0, 0.5}), TimeQuality::kNotIncreasing);
}

TEST(CarmenProfile, ALogWhoseOdometryNeverMovesHasNone) {
  std::string text;
  for (int k = 0; k < 5; ++k) text += Flaser(SE2(), 0.2 * k + 1.0);
  auto log = ReadCarmenLog(WriteText("still.log", text));
  ASSERT_TRUE(log.ok());
  const CarmenProfile p = MeasureCarmenLog(*log);
  EXPECT_FALSE(p.real_odometry);
  EXPECT_EQ(p.odometry, OdometrySource::kNone);
}

// The public logs: every corrected one has GMapping resets and real odometry, and its no-echo
// placeholders are found (README of ../shared/datasets).
TEST(CarmenProfileDatasets, MeasuresThePublicLogs) {
  struct Case {
    const char* file;
    bool resets;
    double threshold_lo, threshold_hi;  // the no-echo threshold found
    TimeQuality times;
  };
  const Case cases[] = {
      {"intel/intel-corrected.log.gz", true, 81.8, 81.9, TimeQuality::kUsable},
      {"aces/aces-corrected.log.gz", true, 49.9, 50.1, TimeQuality::kUsable},
      {"gfs-corrected/acapulco-corrected.log.gz", true, 49.9, 50.1, TimeQuality::kUsable},
      {"gfs-corrected/fhw-corrected.log.gz", true, 51.0, 51.1, TimeQuality::kUsable},
      {"mit-csail/csail-corrected.log.gz", true, 79.9, 81.95, TimeQuality::kConstant},
      {"mit-csail/mit-csail.clf", false, 79.9, 81.95, TimeQuality::kUsable}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    const std::string path = std::string(MANIFOLD_DATASETS_DIR) + "/" + c.file;
    if (!fs::exists(path)) GTEST_SKIP() << path << " not found";
    auto log = ReadCarmenLog(path);
    ASSERT_TRUE(log.ok());
    const CarmenProfile p = MeasureCarmenLog(*log);
    EXPECT_TRUE(p.real_odometry);
    EXPECT_EQ(p.gmapping_resets, c.resets);
    EXPECT_EQ(p.times, c.times);
    ASSERT_TRUE(p.no_echo.threshold_m.has_value());
    EXPECT_GE(*p.no_echo.threshold_m, c.threshold_lo);
    EXPECT_LE(*p.no_echo.threshold_m, c.threshold_hi);
  }
}

}  // namespace
}  // namespace manifold::io

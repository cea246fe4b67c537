#include "io/carmen_log.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace manifold::io {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180.0;

std::string Dataset(const std::string& rel) {
  return std::string(MANIFOLD_DATASETS_DIR) + "/" + rel;
}

std::string TempPath(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "manifold_carmen_test";
  fs::create_directories(dir);
  return (dir / name).string();
}

std::string WriteText(const std::string& name, const std::string& text) {
  const std::string path = TempPath(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::vector<LaserRecord> Lasers(const CarmenLog& log) {
  std::vector<LaserRecord> out;
  for (const auto& r : log.records) {
    if (const auto* l = std::get_if<LaserRecord>(&r)) out.push_back(*l);
  }
  return out;
}

// The raw MIT CSAIL log (3.8 MB) is read once for the whole binary.
class MitCsailLog : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!fs::exists(Dataset("mit-csail/mit-csail.clf"))) return;
    auto log = ReadCarmenLog(Dataset("mit-csail/mit-csail.clf"));
    ASSERT_TRUE(log.ok()) << log.error().Message();
    log_ = new CarmenLog(std::move(log).value());
  }
  static void TearDownTestSuite() {
    delete log_;
    log_ = nullptr;
  }
  void SetUp() override {
    if (log_ == nullptr) GTEST_SKIP() << "mit-csail.clf not found under " MANIFOLD_DATASETS_DIR;
  }
  static CarmenLog* log_;
};
CarmenLog* MitCsailLog::log_ = nullptr;

TEST_F(MitCsailLog, Reads1988FlaserOf361BeamsWithoutWarnings) {
  EXPECT_EQ(log_->counts.flaser, 1988u);
  EXPECT_EQ(log_->counts.odom, 0u);
  EXPECT_EQ(log_->counts.comment, 3u);
  EXPECT_TRUE(log_->warnings.empty())
      << log_->warnings.front().line_no << ": " << log_->warnings.front().what;
  const auto lasers = Lasers(*log_);
  ASSERT_EQ(lasers.size(), 1988u);
  for (const auto& l : lasers) ASSERT_EQ(l.scan.ranges_m.size(), 361u);
  // 361 beams: -90..+90 at 0.5 degrees.
  const auto& s = lasers.front().scan;
  EXPECT_NEAR(s.angle_min_rad, -90.0 * kDeg, 1e-12);
  EXPECT_NEAR(s.BeamAngle(360), 90.0 * kDeg, 1e-12);
  EXPECT_NEAR(lasers.front().scan.timestamp_s, 1134864629.895, 0.01);
  EXPECT_NEAR(lasers.back().scan.timestamp_s - lasers.front().scan.timestamp_s, 424.0, 0.1);
}

TEST_F(MitCsailLog, NoReturnReadingsBecomeRangeMaxAndInvalid) {
  const auto lasers = Lasers(*log_);
  const auto& s = lasers.front().scan;
  EXPECT_NEAR(s.range_max_m, 80.0, 1e-9);
  // The first line holds 81.91 at beam 24 and 1.40 at beam 0.
  EXPECT_NEAR(s.ranges_m[0], 1.40, 1e-6);
  EXPECT_TRUE(s.Valid(0));
  EXPECT_NEAR(s.ranges_m[24], 80.0, 1e-6);
  EXPECT_FALSE(s.Valid(24));
}

struct CorrectedCase {
  const char* file;
  std::size_t flaser, odom, neff, beams;
};

TEST(CarmenLogDatasets, CorrectedGfsLogsHaveTheDocumentedCounts) {
  const CorrectedCase cases[] = {{"intel/intel-corrected.log.gz", 910, 14541, 910, 180},
                                 {"aces/aces-corrected.log.gz", 440, 7814, 440, 180},
                                 {"mit-csail/csail-corrected.log.gz", 406, 2394, 406, 361}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    if (!fs::exists(Dataset(c.file))) GTEST_SKIP() << Dataset(c.file) << " not found";
    auto log = ReadCarmenLog(Dataset(c.file));
    ASSERT_TRUE(log.ok()) << log.error().Message();
    EXPECT_EQ(log->counts.flaser, c.flaser);
    EXPECT_EQ(log->counts.odom, c.odom);
    EXPECT_EQ(log->counts.neff, c.neff);
    EXPECT_EQ(log->counts.corrupt, 0u);
    EXPECT_TRUE(log->warnings.empty());
    const auto lasers = Lasers(*log);
    ASSERT_EQ(lasers.size(), c.flaser);
    EXPECT_EQ(lasers.front().scan.ranges_m.size(), c.beams);
    // gfs logs: the laser pose and the odometry hold the same corrected pose.
    EXPECT_NEAR(lasers[5].laser_pose.x(), lasers[5].odom_pose.x(), 1e-9);
    EXPECT_NEAR(lasers[5].laser_pose.theta(), lasers[5].odom_pose.theta(), 1e-9);
  }
}

// Mean point-to-segment distance (inliers < 0.2 m, ranges < 20 m) of each scan to the previous
// one, both placed at their GMapping-corrected poses: the better fan fits better.
double ConsecutiveScanFit(const std::vector<LaserRecord>& scans) {
  using geometry::Point2;
  auto world = [](const LaserRecord& r) {
    std::vector<Point2> pts;
    for (std::size_t i = 0; i < r.scan.ranges_m.size(); ++i) {
      const double d = r.scan.ranges_m[i];
      if (!r.scan.Valid(i) || d > 20.0) {
        pts.push_back({NAN, NAN});
        continue;
      }
      const double a = r.scan.BeamAngle(i);
      pts.push_back(r.laser_pose * Point2{d * std::cos(a), d * std::sin(a)});
    }
    return pts;
  };
  double sum = 0.0;
  long count = 0;
  for (std::size_t k = 0; k + 1 < scans.size(); ++k) {
    const auto a = world(scans[k]), b = world(scans[k + 1]);
    for (const auto& q : b) {
      if (std::isnan(q.x)) continue;
      double best = 1e9;
      for (std::size_t i = 0; i + 1 < a.size(); ++i) {
        if (std::isnan(a[i].x) || std::isnan(a[i + 1].x) || (a[i] - a[i + 1]).Norm() > 0.3)
          continue;
        const Point2 ab = a[i + 1] - a[i];
        const double t =
            std::clamp((q - a[i]).Dot(ab) / std::max(ab.SquaredNorm(), 1e-12), 0.0, 1.0);
        best = std::min(best, (q - (a[i] + ab * t)).SquaredNorm());
      }
      if (best < 0.04) {
        sum += std::sqrt(best);
        ++count;
      }
    }
  }
  return sum / static_cast<double>(std::max(count, 1L));
}

TEST(CarmenLogDatasets, FanConventionFitsCorrectedPoses) {
  const std::string path = Dataset("intel/intel-corrected.log.gz");
  if (!fs::exists(path)) GTEST_SKIP() << path << " not found";
  CarmenOptions half_open, stretched;
  stretched.fan = FanConvention::kStretched;
  auto a = ReadCarmenLog(path, half_open);
  auto b = ReadCarmenLog(path, stretched);
  ASSERT_TRUE(a.ok() && b.ok());
  auto la = Lasers(*a), lb = Lasers(*b);
  la.resize(200);  // a fifth of the log keeps the test fast; the ordering holds on all of it
  lb.resize(200);
  EXPECT_NEAR(la[0].scan.BeamAngle(179), 89.0 * kDeg, 1e-12);
  EXPECT_NEAR(lb[0].scan.BeamAngle(179), 90.0 * kDeg, 1e-12);
  const double fit_half_open = ConsecutiveScanFit(la);
  const double fit_stretched = ConsecutiveScanFit(lb);
  RecordProperty("fit_half_open_m", std::to_string(fit_half_open));
  RecordProperty("fit_stretched_m", std::to_string(fit_stretched));
  EXPECT_LT(fit_half_open, fit_stretched)
      << "half-open " << fit_half_open << " m, stretched " << fit_stretched << " m";
}

std::string Flaser3(const char* ranges,
                    const char* tail = "1 2 0.5 1.1 2.1 0.6 100.25 host 100.26") {
  return std::string("FLASER 3 ") + ranges + " " + tail;
}

TEST(CarmenLog, ParsesFlaserFieldsAndFan) {
  auto r = ParseFlaser(Flaser3("1.5 81.91 2.5"));
  ASSERT_TRUE(r.ok()) << r.error().what;
  EXPECT_NEAR(r->laser_pose.x(), 1.0, 1e-12);
  EXPECT_NEAR(r->laser_pose.theta(), 0.5, 1e-12);
  EXPECT_NEAR(r->odom_pose.y(), 2.1, 1e-12);
  EXPECT_NEAR(r->scan.timestamp_s, 100.25, 1e-12);
  EXPECT_NEAR(r->logger_timestamp_s, 100.26, 1e-12);
  EXPECT_NEAR(r->scan.angle_min_rad, -std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(r->scan.BeamAngle(2), std::numbers::pi / 2, 1e-12);  // odd n: exactly +90
  EXPECT_FALSE(r->scan.Valid(1));
  EXPECT_TRUE(r->scan.Valid(2));
}

TEST(CarmenLog, ParsesRobotLaser1WithMountOffset) {
  // laser 0.3 m ahead of the robot, robot at (1, 2) facing +90 degrees.
  const std::string line =
      "ROBOTLASER1 0 -1.5708 3.14159 0.0174533 50 0.01 0 3 1.0 2.0 60.0 0 "
      "1 2.3 1.5707963267948966 1 2 1.5707963267948966 0.1 0.2 0 0 0 55.5 host 55.6";
  auto r = ParseRobotLaser1(line);
  ASSERT_TRUE(r.ok()) << r.error().what;
  EXPECT_TRUE(r->robot_laser);
  EXPECT_NEAR(r->scan.robot_T_laser.x(), 0.3, 1e-9);
  EXPECT_NEAR(r->scan.robot_T_laser.y(), 0.0, 1e-9);
  EXPECT_NEAR(r->scan.robot_T_laser.theta(), 0.0, 1e-9);
  EXPECT_NEAR(r->scan.range_max_m, 50.0, 1e-12);
  EXPECT_NEAR(r->scan.angle_increment_rad, 0.0174533, 1e-12);
  EXPECT_FALSE(r->scan.Valid(2));  // 60 m > max range
  EXPECT_NEAR(r->scan.timestamp_s, 55.5, 1e-12);
}

TEST(CarmenLog, MalformedLinesAreWarnedWithLineNumbersAndSkipped) {
  std::string text;
  text += "# comment\n";                                               // 1
  text += Flaser3("1 2 3") + "\n";                                     // 2 good
  text += "FLASER 3 1 2 3 1 2 0.5\n";                                  // 3 truncated
  text += Flaser3("1 x 3") + "\n";                                     // 4 non-numeric
  text += "FLASER 4 1 2 3 1 2 0.5 1.1 2.1 0.6 100.25 host 100.26\n";   // 5 wrong count
  text += "FLASER 99999999999 1 2 3\n";                                // 6 huge n
  text += "\n";                                                        // 7 empty
  text += std::string("\x01\xff\xfe binary\x00\x02 junk", 18) + "\n";  // 8 binary
  text += "PARAM robot_frontlaser_offset 0.0 nohost 0\n";              // 9
  text += "TRUEPOS 1 2 3 4 5 6 7 host 8\n";                            // 10 unknown type
  text += "ODOM 1 2 0.1 0.5 0.05 0 200.5 host 200.6\n";                // 11 good
  text += "ODOM 1 2 0.1 0.5\n";                                        // 12 short
  text += "FLASER 3 1 2 -3 1 2 0.5 1.1 2.1 0.6 100.25 host 100.26";    // 13 negative, no \n
  auto log = ReadCarmenLog(WriteText("malformed.log", text));
  ASSERT_TRUE(log.ok()) << log.error().Message();
  ASSERT_EQ(log->records.size(), 2u);
  EXPECT_EQ(std::get<LaserRecord>(log->records[0]).line_no, 2u);
  const auto& odom = std::get<OdomRecord>(log->records[1]);
  EXPECT_EQ(odom.line_no, 11u);
  EXPECT_NEAR(odom.tv_mps, 0.5, 1e-12);
  EXPECT_NEAR(odom.timestamp_s, 200.5, 1e-12);
  std::vector<std::size_t> lines;
  for (const auto& w : log->warnings) lines.push_back(w.line_no);
  EXPECT_EQ(lines, (std::vector<std::size_t>{3, 4, 5, 6, 8, 12, 13}));
  EXPECT_EQ(log->counts.corrupt, 7u);
  EXPECT_EQ(log->counts.empty, 1u);
  EXPECT_EQ(log->counts.param, 1u);
  EXPECT_EQ(log->counts.unknown, 1u);
  EXPECT_EQ(log->params.at("robot_frontlaser_offset"), "0.0");
  EXPECT_NE(log->warnings[3].what.find("exceeds"), std::string::npos) << log->warnings[3].what;
}

TEST(CarmenLog, UnreadableFileIsAnErrorNamingThePath) {
  const std::string path = TempPath("does-not-exist.log");
  auto log = ReadCarmenLog(path);
  ASSERT_FALSE(log.ok());
  EXPECT_NE(log.error().Message().find(path), std::string::npos);
}

std::string WriteGz(const std::string& name, const std::string& text) {
  const std::string path = TempPath(name);
  gzFile f = gzopen(path.c_str(), "wb");
  gzwrite(f, text.data(), static_cast<unsigned>(text.size()));
  gzclose(f);
  return path;
}

TEST(CarmenLog, ReadsGzipAndReportsATruncatedStream) {
  std::string text;
  for (int i = 0; i < 2000; ++i) text += Flaser3("1 2 3") + "\n";
  const std::string path = WriteGz("many.log.gz", text);
  auto log = ReadCarmenLog(path);
  ASSERT_TRUE(log.ok());
  EXPECT_EQ(log->counts.flaser, 2000u);
  EXPECT_TRUE(log->warnings.empty());
  // Cut the compressed file in half: the lines before the cut are kept, then one warning.
  const auto size = fs::file_size(path);
  fs::resize_file(path, size / 2);
  auto cut = ReadCarmenLog(path);
  ASSERT_TRUE(cut.ok());
  EXPECT_GT(cut->counts.flaser, 0u);
  EXPECT_LT(cut->counts.flaser, 2000u);
  ASSERT_FALSE(cut->warnings.empty());
  EXPECT_NE(cut->warnings.back().what.find("read failed"), std::string::npos);
}

TEST(CarmenLog, StreamingReaderYieldsTheSameRecords) {
  std::string text = Flaser3("1 2 3") + "\nODOM 1 2 0.1 0.5 0.05 0 200.5 host 200.6\r\n";
  const std::string path = WriteText("stream.log", text);
  auto reader = CarmenReader::Open(path);
  ASSERT_TRUE(reader.ok());
  auto a = reader->Next();
  auto b = reader->Next();
  ASSERT_TRUE(a && b);
  EXPECT_TRUE(std::holds_alternative<LaserRecord>(*a));
  EXPECT_TRUE(std::holds_alternative<OdomRecord>(*b));  // CR LF tolerated
  EXPECT_FALSE(reader->Next());
  EXPECT_TRUE(reader->warnings().empty());
}

TEST(LineReader, SplitsLongLinesNulBytesAndCrLfAcrossChunks) {
  const std::string long_line(200000, 'a');  // spans several 64 KiB reads
  const std::string nul_line("x\0y", 3);
  const std::string path =
      WriteText("lines.txt", long_line + "\r\n" + nul_line + "\n\n" + "last without newline");
  auto reader = LineReader::Open(path);
  ASSERT_TRUE(reader.ok());
  std::vector<std::string> got;
  while (auto line = reader->Next()) got.emplace_back(*line);
  EXPECT_FALSE(reader->error());
  ASSERT_EQ(got.size(), 4u);
  EXPECT_EQ(got[0], long_line);
  EXPECT_EQ(got[1], nul_line);
  EXPECT_EQ(got[2], "");
  EXPECT_EQ(got[3], "last without newline");
  EXPECT_EQ(reader->line_no(), 4u);
}

// Issue 13: a 20 MB line, /dev/zero or a directory as a log are said to be what they are.
TEST(LineReader, ALineTooLongADirectoryAndTooManyBytesAreClearErrors) {
  const std::string path = WriteText("toolong.txt", "ok\n" + std::string(70000, 'a') + "\nafter\n");
  auto reader = LineReader::Open(path, 65536);
  ASSERT_TRUE(reader.ok());
  EXPECT_EQ(reader->Next().value_or(""), "ok");
  EXPECT_FALSE(reader->Next());
  ASSERT_TRUE(reader->error());
  EXPECT_NE(reader->error()->what.find("line 2 too long"), std::string::npos)
      << reader->error()->what;
  auto zero = LineReader::Open("/dev/zero");
  ASSERT_TRUE(zero.ok());
  EXPECT_FALSE(zero->Next());
  EXPECT_NE(zero->error()->what.find("line 1 too long"), std::string::npos);
  const auto dir = LineReader::Open(fs::path(path).parent_path().string());
  ASSERT_FALSE(dir.ok());
  EXPECT_NE(dir.error().what.find("is a directory"), std::string::npos);
  auto capped = LineReader::Open(path, LineReader::kMaxLineBytes, 1000);
  ASSERT_TRUE(capped.ok());
  while (capped->Next()) {
  }
  ASSERT_TRUE(capped->error());
  EXPECT_NE(capped->error()->what.find("larger than 1000 bytes"), std::string::npos);
  // The CARMEN reader says why it found nothing.
  auto log = ReadCarmenLog("/dev/zero");
  ASSERT_TRUE(log.ok());
  ASSERT_TRUE(log->read_error.has_value());
  EXPECT_NE(log->read_error->what.find("too long"), std::string::npos);
}

TEST(LineReader, ParsesNumbersStrictly) {
  EXPECT_NEAR(ParseDouble("1.13486e+09").value(), 1.13486e9, 1.0);
  EXPECT_NEAR(ParseDouble("+2.5").value(), 2.5, 1e-12);
  EXPECT_FALSE(ParseDouble("nan"));
  EXPECT_FALSE(ParseDouble("inf"));
  EXPECT_FALSE(ParseDouble("1.5x"));
  EXPECT_FALSE(ParseDouble(""));
  EXPECT_FALSE(ParseCount("-3"));
  EXPECT_EQ(ParseCount("361").value(), 361);
  EXPECT_EQ(SplitFields("  a\tb  c ").size(), 3u);
}

}  // namespace
}  // namespace manifold::io

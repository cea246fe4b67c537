#include "station/report_export.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <tuple>

#include "io/atomic_file.h"
#include "io/geotiff.h"
#include "support/files.h"

namespace manifold::station {
namespace {

namespace fs = std::filesystem;

fs::path TempDir() { return manifold::testing::FreshTestDir("bundle"); }

// A 10 m x 6 m room at (-2, 1), walled, unknown outside.
grid::OccupancyGrid Room() {
  const grid::GridOptions o;
  grid::OccupancyGrid g(o, {-3.0, 0.0}, 240, 160);
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const geometry::Point2 c = g.CellCenter({x, y});
      if (c.x < -2.0 || c.x > 8.0 || c.y < 1.0 || c.y > 7.0) continue;
      const bool wall = c.x < -1.9 || c.x > 7.9 || c.y < 1.1 || c.y > 6.9;
      g.SetLogOdds({x, y}, wall ? o.clamp_max : o.clamp_min);
    }
  }
  return g;
}

mapping::ReportInput Input() {
  mapping::ReportInput in;
  in.info = {"manifold", "Room", "2024-01-01 12:00 UTC", 120.0};
  mapping::RobotPath p{"Robot1", {}};
  for (int i = 0; i <= 10; ++i)
    p.poses.push_back({i * 10.0, geometry::SE2(-1.0 + 0.8 * i, 4.0, 0.0)});
  in.paths = {p};
  in.victims = {{1, "Victim1", "alive", "VictRFID", {2.0, 2.0}, {{5.0, "Robot1", {2.0, 2.0}}}},
                {2, "Victim2", "alive", "VictRFID", {3.0, 2.5}, {}},  // 1.1 m from Victim1
                {3, "Victim3", "dead", "VictRFID", {6.0, 6.0}, {}}};
  in.tags = {{7, {0.0, 6.0}, 1, "", std::nullopt, std::nullopt}};
  return in;
}

// The default victim sensor at every pose of the paths.
std::vector<VictimSensorSweep> SweepsOf(const mapping::ReportInput& in) {
  VictimSensorSweep sweep;
  for (const auto& p : in.paths[0].poses) sweep.world_T_robot.push_back(p.world_T_robot);
  return {sweep};
}

TEST(ReportBundle, WritesEveryFileItLists) {
  const fs::path dir = TempDir();
  const mapping::ReportInput in = Input();
  const std::vector<VictimSensorSweep> sweeps = SweepsOf(in);
  const auto summary = WriteReportBundle(dir.string(), Room(), in, sweeps);
  ASSERT_TRUE(summary.ok()) << summary.error().Message();
  const std::set<std::string> expected = {
      "map.tif",       "map.tfw",         "jury.tif",     "jury.tfw",    "annotated.png",
      "annotated.tif", "annotated.tfw",   "victims.txt",  "victims.csv", "tags.csv",
      "paths.geojson", "victims.geojson", "tags.geojson", "report.yaml"};
  EXPECT_EQ(std::set<std::string>(summary->files.begin(), summary->files.end()), expected);
  const std::vector<std::string> listed = ReportBundleFiles();  // what --force clears
  EXPECT_EQ(std::set<std::string>(listed.begin(), listed.end()), expected);
  std::set<std::string> on_disk;
  for (const auto& e : fs::directory_iterator(dir)) on_disk.insert(e.path().filename().string());
  EXPECT_EQ(on_disk, expected);           // and no temporary file left behind
  EXPECT_EQ(summary->victims_found, 2u);  // Victim1 and Victim2 are one
  EXPECT_NEAR(summary->distance_m[0].second, 8.0, 1e-9);
  EXPECT_NEAR(summary->explored_m2, 9.8 * 5.8, 0.5);
  EXPECT_GT(summary->cleared_m2, 5.0);
  EXPECT_LT(summary->cleared_m2, summary->explored_m2);
  const auto txt = io::ReadFile((dir / "victims.txt").string());
  ASSERT_TRUE(txt.ok());
  EXPECT_EQ(*txt, "1, 2.50, 2.25, 0, VictRFID\n3, 6.00, 6.00, 0, VictRFID\nEND\n");
}

TEST(ReportBundle, TheJuryTiffHoldsOnlyItsFourColoursAtThirtyPixelsPerMetre) {
  const fs::path dir = TempDir();
  const mapping::ReportInput in = Input();
  ASSERT_TRUE(WriteReportBundle(dir.string(), Room(), in, SweepsOf(in)).ok());
  const cv::Mat jury = cv::imread((dir / "jury.tif").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(jury.type(), CV_8UC3);
  EXPECT_EQ(jury.cols, 12 * 30);
  EXPECT_EQ(jury.rows, 8 * 30);
  std::set<std::tuple<int, int, int>> colours;
  for (int r = 0; r < jury.rows; ++r) {
    for (int c = 0; c < jury.cols; ++c) {
      const cv::Vec3b px = jury.at<cv::Vec3b>(r, c);
      colours.insert({px[0], px[1], px[2]});
    }
  }
  EXPECT_EQ(colours, (std::set<std::tuple<int, int, int>>{
                         {255, 0, 0}, {255, 255, 255}, {0, 0, 0}, {0, 255, 0}}));  // BGR
  const auto tfw = io::ReadFile((dir / "jury.tfw").string());
  ASSERT_TRUE(tfw.ok());
  EXPECT_EQ(*tfw, io::FormatWorldFile({{-3.0, 8.0}, 1.0 / 30.0, 0}));
}

TEST(ReportBundle, RefusesANonPositiveResolution) {
  BundleOptions o;
  o.pixels_per_m = 0.0;
  EXPECT_FALSE(WriteReportBundle(TempDir().string(), Room(), Input(), {}, o).ok());
}

}  // namespace
}  // namespace manifold::station

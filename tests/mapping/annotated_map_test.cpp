#include "mapping/annotated_map.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "mapping/map_legend.h"

namespace manifold::mapping {
namespace {

// 8 m x 6 m of free space with a wall along x = 4 (y < 3), lower-left corner at (10, -2).
grid::OccupancyGrid Floor() {
  const grid::GridOptions o;
  grid::OccupancyGrid g(o, {10.0, -2.0}, 160, 120);
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const geometry::Point2 c = g.CellCenter({x, y});
      const bool wall = std::abs(c.x - 14.0) < 0.06 && c.y < 1.0;
      g.SetLogOdds({x, y}, wall ? o.clamp_max : o.clamp_min);
    }
  }
  return g;
}

ReportInput Mission() {
  ReportInput in;
  in.info = {"manifold", "Floor", "2024-01-01 12:00", 300.0};
  RobotPath a{"Robot1", {}}, b{"Robot2", {}};
  for (int i = 0; i <= 20; ++i) {
    a.poses.push_back({i * 1.0, geometry::SE2(11.0 + 0.1 * i, 2.0, 0.0)});
    b.poses.push_back({i * 1.0, geometry::SE2(16.0, -1.0 + 0.2 * i, 1.57)});
  }
  in.paths = {a, b};
  in.victims = {{3, "Victim3", "alive", "VictRFID", {12.0, -1.0}, {}}};
  in.tags = {{7, {17.0, 3.5}, 2, "", std::nullopt, std::nullopt}};
  return in;
}

cv::Vec3b Bgr(Rgb c) { return {c.b, c.g, c.r}; }

cv::Vec3b At(const cv::Mat& img, const RasterFrame& f, geometry::Point2 p) {
  const geometry::Point2 px = f.ToPixel(p);
  return img.at<cv::Vec3b>(static_cast<int>(px.y), static_cast<int>(px.x));
}

bool HasColour(const cv::Mat& img, cv::Vec3b colour) {
  for (int r = 0; r < img.rows; ++r) {
    for (int c = 0; c < img.cols; ++c) {
      if (img.at<cv::Vec3b>(r, c) == colour) return true;
    }
  }
  return false;
}

TEST(AnnotatedMap, TheFrameGeoReferencesTheMapInsideThePicture) {
  cv::Mat img;
  const RasterFrame f = RenderAnnotatedMap(Floor(), {}, {}, img);
  ASSERT_EQ(img.type(), CV_8UC3);
  EXPECT_EQ(img.cols, f.width_px);
  EXPECT_EQ(img.rows, f.height_px);
  EXPECT_NEAR(f.pixel_size_m, 1.0 / 30.0, 1e-15);
  EXPECT_GT(f.width_px, 8 * 30);                                    // the map and the margins
  EXPECT_EQ(At(img, f, {14.0, -1.5}), cv::Vec3b(0, 0, 0));          // the wall
  EXPECT_EQ(At(img, f, {13.55, -1.55}), cv::Vec3b(255, 255, 255));  // free, off the grid lines
}

TEST(AnnotatedMap, DrawsMarkersWhereTheyAre) {
  cv::Mat img;
  const ReportInput in = Mission();
  const RasterFrame f = RenderAnnotatedMap(Floor(), {}, in, img);
  EXPECT_EQ(At(img, f, {11.0, 2.0}), Bgr(kStartBlue));
  EXPECT_EQ(At(img, f, {13.0, 2.0}), Bgr(kEndYellow));
  EXPECT_EQ(At(img, f, {16.0, -1.0}), Bgr(kStartBlue));
  EXPECT_EQ(At(img, f, {16.0, 3.0}), Bgr(kEndYellow));
  EXPECT_EQ(At(img, f, {12.0, -1.0}), Bgr(kVictimRed));
  EXPECT_EQ(At(img, f, {17.0, 3.5}), Bgr(kTagOrange));
  EXPECT_EQ(At(img, f, {12.0, 2.0}), Bgr(PathColourOf(0)));  // mid-path
  EXPECT_EQ(At(img, f, {16.0, 1.0}), Bgr(PathColourOf(1)));
}

TEST(AnnotatedMap, ClearedSpaceIsTintedAndTheLegendShowsEveryColour) {
  const grid::OccupancyGrid g = Floor();
  std::vector<std::uint8_t> cleared(g.cells().size(), 0);
  cleared[g.Linear(g.WorldToCell({15.52, 0.52}))] = 1;
  cv::Mat img;
  const RasterFrame f = RenderAnnotatedMap(g, cleared, Mission(), img);
  EXPECT_EQ(At(img, f, {15.52, 0.52}), Bgr(kAnnotatedCleared));
  // The panel right of the map holds the path colours and the cell colours in swatches.
  const int map_right = static_cast<int>(f.ToPixel({18.0, 0.0}).x);
  const cv::Mat panel = img.colRange(map_right + 2, img.cols);
  for (Rgb c : {PathColourOf(0), PathColourOf(1), kAnnotatedUnknown, kAnnotatedCleared, kStartBlue,
                kEndYellow, kVictimRed, kTagOrange}) {
    EXPECT_TRUE(HasColour(panel, Bgr(c))) << int(c.r) << "," << int(c.g) << "," << int(c.b);
  }
}

TEST(AnnotatedMap, PathColoursDifferFromEachOtherAndTheMarkers) {
  for (std::size_t i = 0; i < 8; ++i) {
    for (Rgb m : {kStartBlue, kEndYellow, kVictimRed, kTagOrange}) EXPECT_NE(PathColourOf(i), m);
    for (std::size_t j = 0; j < i; ++j) EXPECT_NE(PathColourOf(i), PathColourOf(j));
  }
}

}  // namespace
}  // namespace manifold::mapping

#include "mapping/map_image.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace manifold::mapping {
namespace {

using geometry::Point2;

// 4 m x 2 m at 5 cm (80 x 40 cells): free inside, a wall along the top (high y) edge,
// a wall along the left edge, unknown in the right quarter.
grid::OccupancyGrid Room() {
  const grid::GridOptions o;
  grid::OccupancyGrid g(o, {-1.0, -0.5}, 80, 40);
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 60; ++x) {
      const bool wall = y == 39 || x == 0;
      g.SetLogOdds({x, y}, wall ? o.clamp_max : o.clamp_min);
    }
  }
  return g;
}

// Writes the picture for a person to look at when MANIFOLD_RENDER_DIR is set.
void MaybeSave(const cv::Mat& img, const std::string& name) {
  if (const char* dir = std::getenv("MANIFOLD_RENDER_DIR")) {
    cv::imwrite(std::string(dir) + "/" + name, img);
  }
}

TEST(ToTrinaryImage, RowZeroIsTheTopAndValuesAreMapSavers) {
  const grid::OccupancyGrid g = Room();
  const cv::Mat img = ToTrinaryImage(g);
  ASSERT_EQ(img.type(), CV_8UC1);
  ASSERT_EQ(img.rows, 40);
  ASSERT_EQ(img.cols, 80);
  for (int c = 0; c < 60; ++c) EXPECT_EQ(img.at<std::uint8_t>(0, c), kTrinaryOccupied) << c;
  for (int r = 0; r < 40; ++r) EXPECT_EQ(img.at<std::uint8_t>(r, 0), kTrinaryOccupied) << r;
  EXPECT_EQ(img.at<std::uint8_t>(39, 30), kTrinaryFree);  // bottom row: free
  EXPECT_EQ(img.at<std::uint8_t>(20, 70), kTrinaryUnknown);
  // The cell at world (0.52, 0.33) is at column 30, row 40 - 1 - 16 = 23.
  const grid::CellIndex c = g.WorldToCell({0.52, 0.33});
  EXPECT_EQ(c, (grid::CellIndex{30, 16}));
  EXPECT_EQ(img.at<std::uint8_t>(23, 30), kTrinaryFree);
  MaybeSave(img, "trinary.png");
}

TEST(RenderAnnotated, ColoursCellsAndDrawsPathsTagsAndVictimsWhereTheyAre) {
  const grid::OccupancyGrid g = Room();
  Annotations a;
  a.title = "test room";
  a.trajectories.push_back({"robot1", {{-0.5, 0.0}, {0.5, 0.0}, {1.0, 0.6}}});
  a.landmarks.push_back({LandmarkKind::kRfidTag, "17", {0.0, 0.9}});
  a.landmarks.push_back({LandmarkKind::kVictim, "Alice", {1.5, 0.2}});
  RenderStyle style;
  style.pixels_per_cell = 3;
  const cv::Mat img = RenderAnnotated(g, a, style);
  MaybeSave(img, "annotated.png");
  ASSERT_EQ(img.type(), CV_8UC3);
  ASSERT_GT(img.rows, 120);  // map, then the footer
  ASSERT_EQ(img.cols, 240);
  const auto at = [&](Point2 p) {
    const Point2 px = WorldToPixel(g, p, 3);
    return img.at<cv::Vec3b>(static_cast<int>(px.y), static_cast<int>(px.x));
  };
  EXPECT_EQ(at({2.7, -0.1}), cv::Vec3b(190, 190, 190));   // unknown: grey
  EXPECT_EQ(at({-0.97, 0.0}), cv::Vec3b(0, 0, 0));        // left wall: black
  EXPECT_EQ(at({0.63, 0.45}), cv::Vec3b(255, 255, 255));  // free, off any line: white
  const cv::Vec3b victim = at({1.5, 0.2});
  EXPECT_GT(victim[2], 200);  // red
  EXPECT_LT(victim[1], 40);
  const cv::Vec3b tag = at({0.0, 0.9});
  EXPECT_GT(tag[2], 200);  // orange
  EXPECT_GT(tag[1], 120);
  EXPECT_LT(tag[0], 40);
  const cv::Vec3b path = at({0.0, 0.0});  // first palette colour (blue), not white
  EXPECT_GT(path[0], 150);
  EXPECT_LT(path[2], 60);
  // 1 m grid line at world x = 0 tints free space.
  EXPECT_NE(at({0.001, -0.3}), cv::Vec3b(255, 255, 255));
}

TEST(RenderAnnotated, EmptyGridGivesATinyGreyPicture) {
  const cv::Mat img = RenderAnnotated(grid::OccupancyGrid());
  EXPECT_FALSE(img.empty());
  EXPECT_EQ(img.type(), CV_8UC3);
}

}  // namespace
}  // namespace manifold::mapping

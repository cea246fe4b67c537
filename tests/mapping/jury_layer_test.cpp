#include "mapping/jury_layer.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <set>
#include <tuple>

#include "mapping/cleared_area.h"
#include "mapping/map_image.h"

namespace manifold::mapping {
namespace {

// 6 m x 4 m at 0.05 m, lower-left corner at (-1.0, 2.0): unknown except a free room
// [0, 4] x [2.5, 5.5] with a wall along its top (y in [5.4, 5.5]) and a pillar at (2, 4).
grid::OccupancyGrid Room() {
  const grid::GridOptions o;
  grid::OccupancyGrid g(o, {-1.0, 2.0}, 120, 80);
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const geometry::Point2 c = g.CellCenter({x, y});
      if (c.x < 0.0 || c.x > 4.0 || c.y < 2.5) continue;
      const bool wall = c.y > 5.4 || ((c - geometry::Point2{2.0, 4.0}).Norm() < 0.2);
      g.SetLogOdds({x, y}, wall ? o.clamp_max : o.clamp_min);
    }
  }
  return g;
}

cv::Vec3b Bgr(Rgb c) { return {c.b, c.g, c.r}; }

cv::Vec3b At(const cv::Mat& img, const RasterFrame& f, geometry::Point2 p) {
  const geometry::Point2 px = f.ToPixel(p);
  return img.at<cv::Vec3b>(static_cast<int>(px.y), static_cast<int>(px.x));
}

TEST(RasterFrame, CoversTheGridFromItsTopLeftCorner) {
  const RasterFrame f = FrameOverGrid(Room(), 30.0);
  EXPECT_NEAR(f.top_left_world.x, -1.0, 1e-12);
  EXPECT_NEAR(f.top_left_world.y, 6.0, 1e-12);
  EXPECT_NEAR(f.pixel_size_m, 1.0 / 30.0, 1e-15);
  EXPECT_EQ(f.width_px, 180);  // 6 m
  EXPECT_EQ(f.height_px, 120);
  const geometry::Point2 c = f.PixelCentre(0, 0);
  EXPECT_NEAR(c.x, -1.0 + 1.0 / 60.0, 1e-12);
  EXPECT_NEAR(c.y, 6.0 - 1.0 / 60.0, 1e-12);
  const RasterFrame p = f.Padded(10, 20, 30, 40);
  EXPECT_NEAR(p.top_left_world.x, -1.0 - 10.0 / 30.0, 1e-12);
  EXPECT_NEAR(p.top_left_world.y, 6.0 + 20.0 / 30.0, 1e-12);
  EXPECT_EQ(p.width_px, 220);
  EXPECT_EQ(p.height_px, 180);
}

TEST(JuryLayer, HoldsOnlyTheFourPureColours) {
  const grid::OccupancyGrid g = Room();
  const std::vector<geometry::SE2> poses = {geometry::SE2(0.5, 3.0, 0.5)};
  const ClearedArea cleared = ComputeClearedArea(g, {}, poses);
  ASSERT_GT(cleared.cleared_cells, 0u);
  for (double ppm : {30.0, 20.0, 47.0}) {  // finer, equal and coarser than the cells
    const RasterFrame f = FrameOverGrid(g, ppm);
    const cv::Mat img = RenderJuryLayer(g, cleared.cells, f);
    ASSERT_EQ(img.type(), CV_8UC3);
    std::set<std::tuple<int, int, int>> colours;
    for (int r = 0; r < img.rows; ++r) {
      for (int c = 0; c < img.cols; ++c) {
        const cv::Vec3b px = img.at<cv::Vec3b>(r, c);
        colours.insert({px[2], px[1], px[0]});
      }
    }
    const std::set<std::tuple<int, int, int>> four = {
        {0, 0, 255}, {255, 255, 255}, {0, 0, 0}, {0, 255, 0}};
    EXPECT_EQ(colours, four) << ppm << " px/m";
  }
}

TEST(JuryLayer, PutsEachCellWhereItIsWithNorthUp) {
  const grid::OccupancyGrid g = Room();
  const std::vector<geometry::SE2> poses = {geometry::SE2(0.5, 3.0, 0.0)};
  const ClearedArea cleared = ComputeClearedArea(g, {}, poses);
  const RasterFrame f = FrameOverGrid(g, 30.0);
  const cv::Mat img = RenderJuryLayer(g, cleared.cells, f);
  EXPECT_EQ(At(img, f, {2.0, 5.45}), Bgr(kJuryOccupied));  // the top wall, near row 15
  EXPECT_LT(f.ToPixel({2.0, 5.45}).y, 20.0);
  EXPECT_EQ(At(img, f, {2.0, 4.0}), Bgr(kJuryOccupied));  // pillar
  EXPECT_EQ(At(img, f, {-0.5, 4.0}), Bgr(kJuryUnknown));  // west of the room
  EXPECT_EQ(At(img, f, {3.0, 2.2}), Bgr(kJuryUnknown));   // south of it
  EXPECT_EQ(At(img, f, {2.0, 3.0}), Bgr(kJuryCleared));   // in front of the sensor
  EXPECT_EQ(At(img, f, {3.8, 5.0}), Bgr(kJuryFree));      // out of its view
  // Without a cleared layer, free is white.
  EXPECT_EQ(At(RenderJuryLayer(g, {}, f), f, {2.0, 3.0}), Bgr(kJuryFree));
}

TEST(TrinaryMap, UsesMapSaversValues) {
  const grid::OccupancyGrid g = Room();
  const RasterFrame f = FrameOverGrid(g, 30.0);
  const cv::Mat img = RenderTrinaryMap(g, f);
  ASSERT_EQ(img.type(), CV_8UC1);
  const auto at = [&](geometry::Point2 p) {
    const geometry::Point2 px = f.ToPixel(p);
    return img.at<std::uint8_t>(static_cast<int>(px.y), static_cast<int>(px.x));
  };
  EXPECT_EQ(at({2.0, 5.45}), kTrinaryOccupied);
  EXPECT_EQ(at({3.8, 5.0}), kTrinaryFree);
  EXPECT_EQ(at({-0.5, 4.0}), kTrinaryUnknown);
}

}  // namespace
}  // namespace manifold::mapping

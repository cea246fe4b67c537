#include "web/map_image.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <random>

#include "web/png.h"

namespace manifold::web {
namespace {

MapImage RandomImage(int width, int height, std::uint32_t seed) {
  std::mt19937 rng(seed);
  MapImage image;
  image.revision = 1;
  image.width = width;
  image.height = height;
  image.cells.resize(static_cast<std::size_t>(width) * height);
  for (auto& c : image.cells) c = static_cast<std::uint8_t>(rng() % 3);
  return image;
}

std::uint8_t Cell(const MapImage& image, int x, int y) {
  return image.cells[static_cast<std::size_t>(y) * image.width + x];
}

TEST(MapImage, FromGridKeepsEveryCellsState) {
  grid::GridOptions options;
  options.resolution_m = 0.1;
  grid::OccupancyGrid grid(options, {-1.0, 2.0}, 7, 5);
  grid.SetLogOdds({1, 0}, 3.0f);   // occupied
  grid.SetLogOdds({2, 4}, -2.0f);  // free
  grid.SetLogOdds({6, 4}, 3.0f);
  const MapImage image = MapImageFromGrid(grid, 12);
  EXPECT_EQ(image.revision, 12u);
  EXPECT_EQ(image.width, 7);
  EXPECT_EQ(image.height, 5);
  EXPECT_NEAR(image.resolution_m, 0.1, 1e-12);
  EXPECT_NEAR(image.origin_world.x, -1.0, 1e-12);
  EXPECT_NEAR(image.origin_world.y, 2.0, 1e-12);
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 7; ++x) {
      const auto state = grid.State({x, y});
      const std::uint8_t expected = state == grid::CellState::kOccupied ? kMapOccupied
                                    : state == grid::CellState::kFree   ? kMapFree
                                                                        : kMapUnknown;
      EXPECT_EQ(Cell(image, x, y), expected) << x << "," << y;
    }
  }
  EXPECT_EQ(Cell(image, 1, 0), kMapOccupied);
  EXPECT_EQ(Cell(image, 2, 4), kMapFree);
  EXPECT_EQ(Cell(image, 0, 0), kMapUnknown);
}

TEST(MapImage, FromGridAgreesWithTheGridsStatesEverywhere) {
  // Random log-odds over the whole clamp range, and cells exactly at the two thresholds.
  grid::GridOptions options;
  grid::OccupancyGrid grid(options, {0.0, 0.0}, 37, 23);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> l(options.clamp_min, options.clamp_max);
  for (int y = 0; y < 23; ++y) {
    for (int x = 0; x < 37; ++x) grid.SetLogOdds({x, y}, l(rng));
  }
  grid.SetLogOdds({0, 0}, grid::ProbabilityToLogOdds(options.occupied_probability));
  grid.SetLogOdds({1, 0}, grid::ProbabilityToLogOdds(options.free_probability));
  const MapImage image = MapImageFromGrid(grid, 1);
  int counts[3] = {0, 0, 0}, wrong = 0;
  for (int y = 0; y < 23; ++y) {
    for (int x = 0; x < 37; ++x) {
      const auto state = grid.State({x, y});
      const std::uint8_t expected = state == grid::CellState::kOccupied ? kMapOccupied
                                    : state == grid::CellState::kFree   ? kMapFree
                                                                        : kMapUnknown;
      wrong += Cell(image, x, y) != expected;
      ++counts[expected];
    }
  }
  EXPECT_EQ(wrong, 0);
  for (int c : counts) EXPECT_GT(c, 50);  // all three states occur
  EXPECT_EQ(Cell(image, 0, 0), kMapOccupied);
  EXPECT_EQ(Cell(image, 1, 0), kMapFree);
}

TEST(MapImage, DownscaleKeepsThinWalls) {
  MapImage image;
  image.width = 10;
  image.height = 7;
  image.resolution_m = 0.05;
  image.origin_world = {1.0, 1.0};
  image.cells.assign(70, kMapFree);
  for (int x = 0; x < 10; ++x) image.cells[6 * 10 + x] = kMapUnknown;  // unknown top row
  for (int y = 0; y < 7; ++y) image.cells[y * 10 + 4] = kMapOccupied;  // a wall one cell thick
  const MapImage small = Downscale(image, 3);
  EXPECT_EQ(small.width, 4);
  EXPECT_EQ(small.height, 3);
  EXPECT_NEAR(small.resolution_m, 0.15, 1e-12);
  EXPECT_NEAR(small.origin_world.x, 1.0, 1e-12);
  for (int y = 0; y < 3; ++y) {
    EXPECT_EQ(Cell(small, 1, y), kMapOccupied) << y;  // block columns 3..5 hold the wall at 4
    // Block row 2 holds only row 6 (unknown): free beats unknown, occupied beats both.
    EXPECT_EQ(Cell(small, 0, y), y == 2 ? kMapUnknown : kMapFree) << y;
    EXPECT_EQ(Cell(small, 3, y), y == 2 ? kMapUnknown : kMapFree) << y;  // column 9 alone
  }
  EXPECT_EQ(DownscaleFactor(image, 2048), 1);
  EXPECT_EQ(DownscaleFactor(image, 5), 2);
  EXPECT_EQ(DownscaleFactor(image, 3), 4);
  EXPECT_EQ(Downscale(image, 1).cells, image.cells);
}

TEST(MapPng, DecodesToThePaletteColoursTopRowFirst) {
  for (const auto& [w, h] : {std::pair{1, 1}, {3, 2}, {4, 4}, {5, 3}, {257, 31}}) {
    const MapImage image = RandomImage(w, h, static_cast<std::uint32_t>(w * 1000 + h));
    const std::string png = EncodeMapPng(image);
    ASSERT_FALSE(png.empty());
    const std::vector<std::uint8_t> bytes(png.begin(), png.end());
    const cv::Mat decoded = cv::imdecode(bytes, cv::IMREAD_COLOR);
    ASSERT_FALSE(decoded.empty()) << w << "x" << h;
    ASSERT_EQ(decoded.cols, w);
    ASSERT_EQ(decoded.rows, h);
    int wrong = 0;
    for (int r = 0; r < h; ++r) {
      for (int x = 0; x < w; ++x) {
        const Rgb expected = kMapPalette[Cell(image, x, h - 1 - r)];
        const cv::Vec3b bgr = decoded.at<cv::Vec3b>(r, x);
        wrong += bgr[2] != expected.r || bgr[1] != expected.g || bgr[0] != expected.b;
      }
    }
    EXPECT_EQ(wrong, 0) << w << "x" << h;
  }
  EXPECT_EQ(EncodeMapPng(MapImage{}), "");
}

TEST(MapPng, CompressesAMapWell) {
  // A 400 x 300 map of rooms: mostly free and unknown runs; 2 bits a pixel before deflate.
  MapImage image;
  image.width = 400;
  image.height = 300;
  image.cells.assign(400 * 300, kMapUnknown);
  for (int y = 20; y < 280; ++y) {
    for (int x = 20; x < 380; ++x) {
      const bool wall = x % 60 == 20 || y % 50 == 20 || x == 379 || y == 279;
      image.cells[y * 400 + x] = wall ? kMapOccupied : kMapFree;
    }
  }
  const std::string png = EncodeMapPng(image);
  EXPECT_LT(png.size(), 400u * 300u / 4 / 10);  // under a tenth of the packed pixels
}

}  // namespace
}  // namespace manifold::web

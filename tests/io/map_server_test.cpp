#include "io/map_server.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "io/atomic_file.h"
#include "support/files.h"

namespace manifold::io {
namespace {

std::filesystem::path TempDir() { return manifold::testing::FreshTestDir("map_server"); }

// 4 x 3 cells: row y = 2 (top) occupied, row 1 free, row 0 unknown except cell (0, 0) occupied.
grid::OccupancyGrid Small() {
  const grid::GridOptions o;
  grid::OccupancyGrid g(o, {-3.25, 1.5}, 4, 3);
  for (int x = 0; x < 4; ++x) {
    g.SetLogOdds({x, 2}, o.clamp_max);
    g.SetLogOdds({x, 1}, o.clamp_min);
  }
  g.SetLogOdds({0, 0}, o.clamp_max);
  return g;
}

TEST(MapServer, FilesAreWhatMapSaverWrites) {
  const auto dir = TempDir();
  ASSERT_TRUE(WriteMapServer(Small(), (dir / "map").string()));
  const auto yaml = ReadFile((dir / "map.yaml").string());
  ASSERT_TRUE(yaml.ok());
  EXPECT_EQ(*yaml,
            "image: map.pgm\nresolution: 0.050000\norigin: [-3.250000, 1.500000, 0.000000]\n"
            "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n\n");
  const auto pgm = ReadFile((dir / "map.pgm").string());
  ASSERT_TRUE(pgm.ok());
  const std::string header = "P5\n# CREATOR: map_saver.cpp 0.050 m/pix\n4 3\n255\n";
  ASSERT_EQ(pgm->size(), header.size() + 12);
  EXPECT_EQ(pgm->substr(0, header.size()), header);
  const std::string pixels = pgm->substr(header.size());
  const std::string expected = {'\0',   '\0',   '\0',   '\0',     // top row: y = 2
                                '\xfe', '\xfe', '\xfe', '\xfe',   // y = 1 free
                                '\0',   '\xcd', '\xcd', '\xcd'};  // y = 0
  EXPECT_EQ(pixels, expected);
  std::filesystem::remove_all(dir);
}

TEST(MapServer, WriteThenReadGivesTheSameCellsAndGeometry) {
  const auto dir = TempDir();
  const grid::OccupancyGrid g = Small();
  ASSERT_TRUE(WriteMapServer(g, (dir / "sub" / "out").string()));
  const auto back = ReadMapServer((dir / "sub" / "out.yaml").string());
  ASSERT_TRUE(back.ok()) << back.error().Message();
  EXPECT_EQ(back->metadata.image, "out.pgm");
  EXPECT_NEAR(back->metadata.resolution_m, 0.05, 1e-12);
  EXPECT_NEAR(back->metadata.occupied_thresh, 0.65, 1e-12);
  EXPECT_NEAR(back->metadata.free_thresh, 0.196, 1e-12);
  EXPECT_FALSE(back->metadata.negate);
  const grid::OccupancyGrid& r = back->grid;
  ASSERT_EQ(r.width(), 4);
  ASSERT_EQ(r.height(), 3);
  EXPECT_NEAR(r.origin().x, -3.25, 1e-9);
  EXPECT_NEAR(r.origin().y, 1.5, 1e-9);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 4; ++x) EXPECT_EQ(r.State({x, y}), g.State({x, y})) << x << "," << y;
  }
  std::filesystem::remove_all(dir);
}

TEST(MapServer, ReadsWorldFilesWithExtraKeysNegateAndPngImages) {
  const auto dir = TempDir();
  cv::Mat img(2, 3, CV_8UC1);
  img.at<std::uint8_t>(0, 0) = 255;  // negate: bright = occupied
  img.at<std::uint8_t>(0, 1) = 0;    // free
  img.at<std::uint8_t>(0, 2) = 100;  // p = 0.39: unknown
  img.at<std::uint8_t>(1, 0) = 200;  // p = 0.78: occupied
  img.at<std::uint8_t>(1, 1) = 30;   // p = 0.12: free
  img.at<std::uint8_t>(1, 2) = 255;
  ASSERT_TRUE(cv::imwrite((dir / "world.png").string(), img));
  ASSERT_TRUE(
      WriteFileAtomically((dir / "world.yaml").string(),
                          "name: test\nimage: world.png\nresolution: 0.1\n"
                          "origin: [1.0, -2.0, 0.0]\nnegate: 1\noccupied_thresh: 0.7\n"
                          "free_thresh: 0.2\nstart_poses: [{tag: a, x: 0, y: 0, yaw: 0}]\n"));
  const auto back = ReadMapServer((dir / "world.yaml").string());
  ASSERT_TRUE(back.ok()) << back.error().Message();
  const grid::OccupancyGrid& g = back->grid;
  EXPECT_NEAR(g.resolution_m(), 0.1, 1e-12);
  EXPECT_EQ(g.State({0, 1}), grid::CellState::kOccupied);  // image row 0 = top = y 1
  EXPECT_EQ(g.State({1, 1}), grid::CellState::kFree);
  EXPECT_EQ(g.State({2, 1}), grid::CellState::kUnknown);
  EXPECT_EQ(g.State({0, 0}), grid::CellState::kOccupied);
  EXPECT_EQ(g.State({1, 0}), grid::CellState::kFree);
  EXPECT_EQ(g.StateAt({1.05, -1.85}), grid::CellState::kOccupied);  // world → cell (0, 1)
  std::filesystem::remove_all(dir);
}

// An image's header is checked before it is decoded (issue 13: a PGM claiming 100000 x 100000
// aborted `eval map` with an uncaught cv::Exception); /dev/zero as the map is a clear error.
TEST(MapServer, AnImageClaimingTooManyPixelsOrAnEndlessFileIsAClearError) {
  const auto dir = TempDir();
  const std::string yaml = (dir / "m.yaml").string();
  ASSERT_TRUE(WriteFileAtomically(yaml, "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"));
  ASSERT_TRUE(WriteFileAtomically((dir / "m.pgm").string(), "P5\n100000 100000\n255\n\x01\x02"));
  auto r = ReadMapServer(yaml);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().Message().find("100000 x 100000 pixels"), std::string::npos)
      << r.error().Message();
  ASSERT_TRUE(WriteFileAtomically((dir / "m.pgm").string(), "GIF89a not an image"));
  r = ReadMapServer(yaml);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().Message().find("not a PGM"), std::string::npos) << r.error().Message();
  r = ReadMapServer("/dev/zero");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().Message().find("larger than"), std::string::npos) << r.error().Message();
  r = ReadMapServer(dir.string());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().Message().find("is a directory"), std::string::npos) << r.error().Message();
  std::filesystem::remove_all(dir);
}

TEST(MapServer, ErrorsNameTheFileAndTheKey) {
  const auto dir = TempDir();
  const std::string yaml = (dir / "m.yaml").string();
  ASSERT_TRUE(WriteFileAtomically(yaml, "image: m.pgm\norigin: [0, 0, 0]\n"));
  auto r = ReadMapServer(yaml);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().Message().find("resolution"), std::string::npos);
  EXPECT_NE(r.error().Message().find("m.yaml"), std::string::npos);
  ASSERT_TRUE(WriteFileAtomically(yaml, "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"));
  r = ReadMapServer(yaml);
  ASSERT_FALSE(r.ok());  // the image is missing
  EXPECT_NE(r.error().Message().find("m.pgm"), std::string::npos);
  ASSERT_TRUE(WriteFileAtomically(
      yaml, "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nmode: scale\n"));
  r = ReadMapServer(yaml);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().Message().find("mode"), std::string::npos);
  ASSERT_TRUE(WriteFileAtomically(yaml, "image: [oops\n"));
  EXPECT_FALSE(ReadMapServer(yaml).ok());
  EXPECT_FALSE(ReadMapServer((dir / "absent.yaml").string()).ok());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace manifold::io

// The truth of the cleared layer from true victim-sensor poses in the testroom world, and a jury
// layer read back cell for cell.
#include "evaluation/cleared_truth.h"

#include <gtest/gtest.h>

#include <cmath>

#include "io/tum.h"
#include "support/files.h"

namespace manifold::evaluation {
namespace {

namespace fs = std::filesystem;

const std::string kWorld = std::string(MANIFOLD_SOURCE_DIR) + "/maps/testroom/world.yaml";

// One robot at (1, 1) looking up (+y), with the world's VictRFID (6 m, 40 degrees): Victim1 at
// (1.59, 2.83) is 1.9 m ahead, 18 degrees to the right; Victim4 (0.89, 5.42) 4.4 m ahead, 1 degree
// to the left; Victim8 (2.92, 4.34) is 30 degrees off, Victim7 (5.02, 7.37) 7.5 m away, the
// others to the side or behind.
fs::path TruthDir() {
  const fs::path dir = manifold::testing::FreshTestDir("cleared_truth");
  fs::create_directories(dir / "victim_sensor");
  const geometry::SE2 pose(1.0, 1.0, M_PI / 2);
  EXPECT_TRUE(
      io::WriteTum((dir / "victim_sensor" / "Robot1.tum").string(), {{1.0, pose}, {2.0, pose}}));
  return dir;
}

// A jury layer over `marked`'s grid: green where marked, blue elsewhere, shifted by dx_m.
io::GeoRaster JuryOf(const MarkedCells& marked, double dx_m) {
  const grid::OccupancyGrid& g = marked.grid;
  cv::Mat img(g.height(), g.width(), CV_8UC3, cv::Vec3b(255, 0, 0));
  for (int r = 0; r < g.height(); ++r) {
    for (int c = 0; c < g.width(); ++c) {
      if (marked.cells[g.Linear({c, g.height() - 1 - r})] != 0) {
        img.at<cv::Vec3b>(r, c) = cv::Vec3b(0, 255, 0);
      }
    }
  }
  const double res = g.resolution_m();
  io::GeoReference ref;
  ref.pixel_size_m = res;
  ref.top_left_world = {g.origin().x + dx_m, g.origin().y + g.height() * res};
  return {img, ref};
}

TEST(ClearedTruth, TheAreaAndTheVictimsInViewOfTheTruePoses) {
  const auto truth = LoadClearedTruth(kWorld, TruthDir().string());
  ASSERT_TRUE(truth.ok()) << truth.error().Message();
  EXPECT_EQ(truth->poses, 2u);
  EXPECT_EQ(truth->victims_in_view, (std::vector<std::int64_t>{1, 4}));
  EXPECT_NEAR(truth->range_m, 6.0, 1e-9);  // config/sim.yaml sim.victim
  EXPECT_NEAR(truth->fov_rad, 0.6981, 1e-4);
  ASSERT_GT(truth->range_m, 2.0);
  const grid::OccupancyGrid& g = truth->in_view.grid;
  const double cell_m2 = g.resolution_m() * g.resolution_m();
  std::size_t marked = 0;
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      if (truth->in_view.cells[g.Linear({x, y})] == 0) continue;
      ++marked;
      const geometry::Point2 p = g.CellCenter({x, y});
      const double dx = p.x - 1.0, dy = p.y - 1.0;
      // Within range (plus a cell) and in front of the robot.
      EXPECT_LE(std::hypot(dx, dy), truth->range_m + g.resolution_m()) << x << "," << y;
      EXPECT_GT(dy, -g.resolution_m()) << x << "," << y;
    }
  }
  // The cone of 40 degrees and 6 m is about 12.6 m2; the room's walls cut it (up to y = 8).
  EXPECT_GT(static_cast<double>(marked) * cell_m2, 3.0);
  EXPECT_LT(static_cast<double>(marked) * cell_m2,
            0.5 * truth->fov_rad * std::pow(truth->range_m, 2) + 0.5);
}

TEST(ClearedTruth, AJuryLayerMarkingExactlyTheTruthScoresOneAndAShiftedOneLess) {
  const auto truth = LoadClearedTruth(kWorld, TruthDir().string());
  ASSERT_TRUE(truth.ok()) << truth.error().Message();
  const MarkedCells same = ClearedOfJury(JuryOf(truth->in_view, 0.0));
  const ClearedScore exact =
      ScoreCleared(same.grid, same.cells, truth->in_view.grid, truth->in_view.cells);
  EXPECT_NEAR(exact.precision, 1.0, 1e-9);
  EXPECT_NEAR(exact.recall, 1.0, 1e-9);
  EXPECT_NEAR(exact.estimate_m2, exact.truth_m2, 1e-9);
  const MarkedCells shifted = ClearedOfJury(JuryOf(truth->in_view, 1.0));
  const ClearedScore off =
      ScoreCleared(shifted.grid, shifted.cells, truth->in_view.grid, truth->in_view.cells);
  EXPECT_LT(off.precision, 0.9);
  EXPECT_GT(off.precision, 0.1);
}

TEST(ClearedTruth, ATruthWithoutVictimSensorPosesIsAnError) {
  const fs::path dir = manifold::testing::FreshTestDir("cleared_truth_empty");
  const auto truth = LoadClearedTruth(kWorld, dir.string());
  ASSERT_FALSE(truth.ok());
  EXPECT_NE(truth.error().Message().find("victim-sensor poses"), std::string::npos)
      << truth.error().Message();
}

}  // namespace
}  // namespace manifold::evaluation

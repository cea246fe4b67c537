#include "evaluation/map_sharpness.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace manifold::evaluation {
namespace {

using geometry::Point2;
using geometry::SE2;

// The endpoints, in the robot frame, of a robot at `pose` seeing the wall x = 5.05 (y in
// [-2, 2]), one point every 0.05 m, each 0.025 m or more from a 0.1 m cell's border.
std::vector<Point2> WallSeenFrom(const SE2& pose) {
  std::vector<Point2> out;
  const SE2 robot_T_world = pose.Inverse();
  for (int i = 0; i < 80; ++i) out.push_back(robot_T_world * Point2{5.05, -1.975 + 0.05 * i});
  return out;
}

TEST(MapSharpness, CountsTheCellsOfOneWallOnce) {
  std::vector<SE2> poses;
  std::vector<std::vector<Point2>> points;
  for (int k = 0; k < 10; ++k) {
    poses.push_back(SE2(0.1 * k, 0.02 * k, 0.01 * k));
    points.push_back(WallSeenFrom(poses.back()));
  }
  // Placed at their true poses the ten scans fall on the same wall: one column of 0.1 m cells
  // (x in [5.0, 5.1)), 40 cells from y = -2 to 2.
  const Sharpness s = MapSharpness(points, poses, 0.1, 5);
  EXPECT_EQ(s.cells, 40u);
  EXPECT_EQ(s.window_cells, 2u * 40u);  // two windows of five scans
}

TEST(MapSharpness, AMisplacedTrajectoryHitsMoreCells) {
  std::vector<SE2> truth, noisy;
  std::vector<std::vector<Point2>> points;
  std::mt19937 rng(7);
  std::normal_distribution<double> xy(0.0, 0.05), th(0.0, 0.01);
  for (int k = 0; k < 40; ++k) {
    truth.push_back(SE2(0.05 * k, 0.0, 0.0));
    points.push_back(WallSeenFrom(truth.back()));
    noisy.push_back(SE2(truth.back().x() + xy(rng), xy(rng), th(rng)));
  }
  const Sharpness sharp = MapSharpness(points, truth);
  const Sharpness blurred = MapSharpness(points, noisy);
  EXPECT_LT(sharp.cells, blurred.cells);
  EXPECT_LT(sharp.window_cells, blurred.window_cells);
  EXPECT_GT(static_cast<double>(blurred.cells) / static_cast<double>(sharp.cells), 1.5);
}

TEST(MapSharpness, EmptyOrMismatchedInputsCountWhatTheyShare) {
  EXPECT_EQ(MapSharpness({}, {}).cells, 0u);
  const std::vector<SE2> poses{SE2()};
  const std::vector<std::vector<Point2>> points{WallSeenFrom(SE2()), WallSeenFrom(SE2())};
  EXPECT_EQ(MapSharpness(points, poses, 0.1, 0).cells, 40u);  // the second scan has no pose
  EXPECT_EQ(MapSharpness(points, poses, 0.1, 0).window_cells, 0u);
}

}  // namespace
}  // namespace manifold::evaluation

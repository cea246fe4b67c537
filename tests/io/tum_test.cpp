#include "io/tum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include "io/atomic_file.h"

namespace manifold::io {
namespace {

namespace fs = std::filesystem;

std::string TempPath(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "manifold_tum_test";
  fs::create_directories(dir);
  return (dir / name).string();
}

TEST(Tum, RoundTripKeepsEpochTimestampsAndPoses) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> xy(-500.0, 500.0),
      yaw(-std::numbers::pi, std::numbers::pi);
  std::vector<StampedPose> poses;
  for (int i = 0; i < 200; ++i) {
    poses.push_back({976052896.784509 + 0.2 * i, geometry::SE2(xy(rng), xy(rng), yaw(rng))});
  }
  poses.push_back({1.0, geometry::SE2(0, 0, std::numbers::pi)});  // yaw ±pi wraps consistently
  const std::string path = TempPath("traj.tum");
  ASSERT_TRUE(WriteTum(path, poses).ok());
  auto back = ReadTum(path);
  ASSERT_TRUE(back.ok()) << back.error().Message();
  ASSERT_EQ(back->size(), poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_NEAR((*back)[i].timestamp_s, poses[i].timestamp_s, 1e-6);  // µs at epoch seconds
    EXPECT_NEAR((*back)[i].pose.x(), poses[i].pose.x(), 1e-6);
    EXPECT_NEAR((*back)[i].pose.y(), poses[i].pose.y(), 1e-6);
    EXPECT_NEAR(geometry::AngleDiff((*back)[i].pose.theta(), poses[i].pose.theta()), 0.0, 1e-8);
  }
}

TEST(Tum, FormatIsPlanarWithAYawQuaternion) {
  const std::string text = FormatTum({{12.5, geometry::SE2(1.0, -2.0, std::numbers::pi / 2)}});
  EXPECT_EQ(text, "12.500000 1.000000 -2.000000 0 0 0 0.707106781 0.707106781\n");
}

TEST(Tum, ReadsForeignFilesWithCommentsAndUnnormalisedQuaternions) {
  const std::string path = TempPath("foreign.tum");
  // yaw 90 degrees, quaternion scaled by 2; z ignored.
  ASSERT_TRUE(WriteFileAtomically(path,
                                  "# timestamp tx ty tz qx qy qz qw\n\n"
                                  "1.5 3 4 9 0 0 1.41421356 1.41421356\n")
                  .ok());
  auto poses = ReadTum(path);
  ASSERT_TRUE(poses.ok());
  ASSERT_EQ(poses->size(), 1u);
  EXPECT_NEAR((*poses)[0].pose.theta(), std::numbers::pi / 2, 1e-8);
  EXPECT_NEAR((*poses)[0].pose.y(), 4.0, 1e-12);
}

TEST(Tum, CorruptLineIsAnErrorWithItsLineNumber) {
  const std::string path = TempPath("corrupt.tum");
  ASSERT_TRUE(WriteFileAtomically(path, "1 0 0 0 0 0 0 1\n2 0 0 0 0 0 x 1\n").ok());
  auto poses = ReadTum(path);
  ASSERT_FALSE(poses.ok());
  EXPECT_NE(poses.error().Message().find("corrupt.tum:2"), std::string::npos);
  EXPECT_FALSE(ReadTum(TempPath("absent.tum")).ok());
}

}  // namespace
}  // namespace manifold::io

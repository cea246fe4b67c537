#include "config/slam_config.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include "support/files.h"

namespace manifold::config {
namespace {

std::string Write(const std::string& name, const std::string& text) {
  return manifold::testing::WriteText(manifold::testing::FreshTestDir("slam_config") / (name + ".yaml"), text);
}

TEST(SlamConfig, OnlineLoopClosingIsOptIn) {  // every other default: round_trip_test.cpp
  EXPECT_EQ(DefaultSlamConfig().online_every_nodes, -1);
}

// A replayed log is measured and gets its prior chosen unless a file names one.
TEST(SlamConfig, MotionPriorAutoIsTheDefaultUntilAPriorIsNamed) {
  EXPECT_TRUE(DefaultSlamConfig().motion_prior_auto);
  auto named = LoadSlamConfig(Write("named", "slam: {motion_prior: odometry}\n"));
  ASSERT_TRUE(named.ok()) << named.error().Message();
  EXPECT_FALSE(named->motion_prior_auto);
  EXPECT_EQ(named->slam.motion_prior, slam::MotionPrior::kOdometry);
  auto automatic = LoadSlamConfig(Write("auto", "slam: {motion_prior: auto}\n"));
  ASSERT_TRUE(automatic.ok()) << automatic.error().Message();
  EXPECT_TRUE(automatic->motion_prior_auto);
}

// What the settings leave to the input: the prior by its odometry, other robots dropped from
// matching only where there are other robots; a named prior stays.
TEST(SlamConfig, ChooseForInputPicksThePriorAndTheBlobsFromTheInput) {
  const SlamConfig d = DefaultSlamConfig();
  EXPECT_EQ(ChooseForInput(d, {true, 1}).slam.motion_prior, slam::MotionPrior::kOdometry);
  EXPECT_EQ(ChooseForInput(d, {false, 1}).slam.motion_prior,
            slam::MotionPrior::kConstantVelocity);
  EXPECT_NEAR(ChooseForInput(d, {true, 1}).slam.matcher.model.drop_blobs_narrower_than_m, 0.0,
              1e-12);
  EXPECT_NEAR(ChooseForInput(d, {true, 3}).slam.matcher.model.drop_blobs_narrower_than_m,
              d.slam.matcher.model.drop_blobs_narrower_than_m, 1e-12);
  EXPECT_GT(d.slam.matcher.model.drop_blobs_narrower_than_m, 0.0);
  auto named = LoadSlamConfig(Write("none", "slam: {motion_prior: none}\n"));
  ASSERT_TRUE(named.ok()) << named.error().Message();
  EXPECT_EQ(ChooseForInput(*named, {true, 2}).slam.motion_prior, slam::MotionPrior::kNone);
}

TEST(SlamConfig, ReadsValuesAndChoices) {
  auto c = LoadSlamConfig(Write("ok", "slam:\n  motion_prior: odometry\n  new_node: {distance_m: 1.5}\n"
                                      "map: {resolution_m: 0.1}\n"));
  ASSERT_TRUE(c.ok()) << c.error().Message();
  EXPECT_EQ(c->slam.motion_prior, slam::MotionPrior::kOdometry);
  EXPECT_NEAR(c->slam.new_node_distance_m, 1.5, 1e-12);
  EXPECT_NEAR(c->map.resolution_m, 0.1, 1e-12);
}

TEST(SlamConfig, ErrorsNameTheFileAndTheKey) {
  struct Case {
    std::string text, where, what;
  } cases[] = {
      {"slam: {new_node: {distanse_m: 1}}\n", "slam.new_node.distanse_m", "unknown key"},
      {"slam: {motion_prior: gps}\n", "slam.motion_prior", "not one of"},
      {"slam: {matcher: {max_iterations: 0}}\n", "slam.matcher.max_iterations", "out of range"},
      {"map: {resolution_m: fine}\n", "map.resolution_m", "number"},
      {"mapping: {}\n", "mapping", "unknown key"},
      {"slam: [1, 2\n", "", "YAML syntax error"},
  };
  int i = 0;
  for (const auto& k : cases) {
    const std::string path = Write("bad" + std::to_string(i++), k.text);
    auto c = LoadSlamConfig(path);
    ASSERT_FALSE(c.ok()) << k.text;
    const std::string msg = c.error().Message();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(k.where), std::string::npos) << msg;
    EXPECT_NE(msg.find(k.what), std::string::npos) << msg;
  }
  EXPECT_FALSE(LoadSlamConfig("/no/such/slam.yaml").ok());
}

}  // namespace
}  // namespace manifold::config

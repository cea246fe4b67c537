#include "config/slam_config.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace manifold::config {
namespace {

std::string Write(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("manifold_slamcfg_" + std::to_string(::getpid()) + "_" + name + ".yaml");
  std::ofstream(path) << text;
  return path.string();
}

TEST(SlamConfig, ShippedFileLoadsAndEqualsTheBuiltInDefaults) {
  auto c = LoadSlamConfig(std::string(MANIFOLD_SOURCE_DIR) + "/config/slam.yaml");
  ASSERT_TRUE(c.ok()) << c.error().Message();
  const SlamConfig d = DefaultSlamConfig();
  EXPECT_EQ(c->slam.motion_prior, d.slam.motion_prior);
  EXPECT_DOUBLE_EQ(c->slam.new_node_distance_m, d.slam.new_node_distance_m);
  EXPECT_DOUBLE_EQ(c->slam.reloc_old_radius_m, d.slam.reloc_old_radius_m);
  EXPECT_EQ(c->slam.matcher.max_iterations, d.slam.matcher.max_iterations);
  EXPECT_DOUBLE_EQ(c->map.max_range_m, d.map.max_range_m);
  EXPECT_EQ(c->map.clear_no_echo_beams, d.map.clear_no_echo_beams);
  EXPECT_EQ(c->slam.odometry_bridges_failures, d.slam.odometry_bridges_failures);
  EXPECT_DOUBLE_EQ(c->slam.odometry_sigma_per_m, d.slam.odometry_sigma_per_m);
  EXPECT_EQ(c->close_loops, d.close_loops);
  EXPECT_EQ(c->loop_closure.proximity, d.loop_closure.proximity);
  EXPECT_EQ(c->loop_closure.proximity_stride, d.loop_closure.proximity_stride);
  EXPECT_DOUBLE_EQ(c->loop_closure.proximity_radius_m, d.loop_closure.proximity_radius_m);
  EXPECT_DOUBLE_EQ(c->loop_closure.proximity_window_m, d.loop_closure.proximity_window_m);
  EXPECT_DOUBLE_EQ(c->loop_closure.covariance_floor_m, d.loop_closure.covariance_floor_m);
  EXPECT_DOUBLE_EQ(c->loop_closure.covariance_floor_rad, d.loop_closure.covariance_floor_rad);
  EXPECT_EQ(c->loop_closure.proximity_passes, d.loop_closure.proximity_passes);
  EXPECT_DOUBLE_EQ(c->loop_closure.proximity_recent_max_match_from_guess_m,
                   d.loop_closure.proximity_recent_max_match_from_guess_m);
  EXPECT_EQ(c->online_every_nodes, d.online_every_nodes);
  EXPECT_EQ(d.online_every_nodes, 0);  // online closing is opt-in
}

TEST(SlamConfig, KeyframeLogSettingsLoad) {
  auto c = LoadSlamConfig(std::string(MANIFOLD_SOURCE_DIR) + "/config/slam-keyframes.yaml");
  ASSERT_TRUE(c.ok()) << c.error().Message();
  EXPECT_NEAR(c->slam.matcher.min_overlap_ratio, 0.15, 1e-12);
  EXPECT_NEAR(c->loop_closure.loss_scale, 10.0, 1e-12);
  EXPECT_EQ(c->online_every_nodes, 25);
  EXPECT_EQ(c->loop_closure.proximity_stride, 1);
  EXPECT_NEAR(c->loop_closure.proximity_radius_m, 2.0, 1e-12);
  // Everything else is slam.yaml's default.
  EXPECT_EQ(c->slam.motion_prior, DefaultSlamConfig().slam.motion_prior);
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

#include "config/sim_config.h"

#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include "support/files.h"

#include "usarsim/dialect.h"

namespace manifold::config {
namespace {

std::string WriteTemp(const std::string& name, const std::string& text) {
  return manifold::testing::WriteText(manifold::testing::FreshTestDir("sim_config") / name, text);
}

TEST(SimConfigTest, ShippedConfigLoadsWithTheProtocolDefaults) {
  auto o = LoadSimConfig(std::string(MANIFOLD_SOURCE_DIR) + "/config/sim.yaml");
  ASSERT_TRUE(o.ok()) << o.error().Message();
  EXPECT_NEAR(o->laser.rate_hz, 5.0, 1e-12);
  EXPECT_EQ(o->LaserBeams(), 181);
  EXPECT_NEAR(o->laser.max_range_m, 20.0, 1e-12);
  EXPECT_NEAR(o->robot.wheel_separation_m, 0.4712, 1e-12);
  EXPECT_NEAR(o->rfid.range_m, 3.0, 1e-12);
  EXPECT_NEAR(o->victim.range_m, 6.0, 1e-12);
  EXPECT_EQ(o->releaser.tags_per_robot, 20);
}

TEST(SimConfigTest, ValuesOverrideDefaultsAndAbsentKeysKeepThem) {
  auto o = LoadSimConfig(WriteTemp("a.yaml",
                                   "sim:\n  physics_step_s: 0.02\n  laser: {rate_hz: 10, "
                                   "noise_sigma_m: 0.03}\n  victim_parts: {enabled: true}\n"));
  ASSERT_TRUE(o.ok()) << o.error().Message();
  EXPECT_NEAR(o->physics_step_s, 0.02, 1e-12);
  EXPECT_NEAR(o->laser.rate_hz, 10.0, 1e-12);
  EXPECT_NEAR(o->laser.noise_sigma_m, 0.03, 1e-12);
  EXPECT_NEAR(o->laser.max_range_m, 20.0, 1e-12);
  EXPECT_TRUE(o->victim_parts.enabled);
}

TEST(SimConfigTest, UnknownKeysAreErrorsNamingTheKey) {
  const std::string path = WriteTemp("b.yaml", "sim:\n  laser:\n    rate_hz: 5\n    colour: red\n");
  auto o = LoadSimConfig(path);
  ASSERT_FALSE(o.ok());
  EXPECT_EQ(o.error().where, path + ": sim.laser.colour");
  auto top = LoadSimConfig(WriteTemp("c.yaml", "sim: {}\nsimm: {}\n"));
  ASSERT_FALSE(top.ok());
  EXPECT_NE(top.error().where.find("simm"), std::string::npos);
  auto section = LoadSimConfig(WriteTemp("d.yaml", "sim: {lasers: {}}\n"));
  ASSERT_FALSE(section.ok());
  EXPECT_NE(section.error().where.find("sim.lasers"), std::string::npos);
}

TEST(SimConfigTest, BadValuesAreErrorsNamingTheKey) {
  struct Case {
    const char* yaml;
    const char* key;
  };
  for (const Case& c :
       {Case{"sim: {laser: {rate_hz: -1}}", "sim.laser.rate_hz"},
        Case{"sim: {laser: {rate_hz: fast}}", "sim.laser.rate_hz"},
        Case{"sim: {physics_step_s: 0}", "sim.physics_step_s"},
        Case{"sim: {robot: {radius_m: [1, 2]}}", "sim.robot.radius_m"},
        Case{"sim: {victim_parts: {enabled: maybe}}", "sim.victim_parts.enabled"},
        Case{"sim: {releaser: {tags_per_robot: 2.5}}", "sim.releaser.tags_per_robot"},
        Case{"sim: {laser: {min_range_m: 30}}", "sim.laser"}}) {
    const std::string path = WriteTemp("e.yaml", c.yaml);
    auto o = LoadSimConfig(path);
    ASSERT_FALSE(o.ok()) << c.yaml;
    EXPECT_EQ(o.error().where, path + ": " + c.key) << c.yaml << " -> " << o.error().Message();
  }
}

TEST(SimConfigTest, MissingFileAndSyntaxErrorsNameTheFile) {
  auto missing = LoadSimConfig("/nonexistent/sim.yaml");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().where, "/nonexistent/sim.yaml");
  const std::string path = WriteTemp("f.yaml", "sim: {laser: [\n");
  auto broken = LoadSimConfig(path);
  ASSERT_FALSE(broken.ok());
  EXPECT_EQ(broken.error().where, path);
}

TEST(SimConfigTest, DialectSensorsAndServerLimits) {
  auto o = LoadSimConfig(
      WriteTemp("f.yaml",
                "sim:\n  dialect: ut2004\n  server: {max_connections: 3, idle_timeout_s: 5, "
                "write_per_line: true}\n  rfid: {enabled: false}\n  laser: {name: lms200}\n"
                "  releaser: {per_run_ids: false}\n"));
  ASSERT_TRUE(o.ok()) << o.error().Message();
  EXPECT_EQ(o->WireDialect(), usarsim::Dialect::kUt2004);
  EXPECT_EQ(o->server.max_connections, 3);
  EXPECT_NEAR(o->server.idle_timeout_s, 5.0, 1e-12);
  EXPECT_TRUE(o->server.write_per_line);
  EXPECT_FALSE(o->rfid.enabled);
  EXPECT_TRUE(o->victim.enabled);
  EXPECT_EQ(o->laser.name, "lms200");
  EXPECT_FALSE(o->releaser.per_run_ids);
  auto shipped = LoadSimConfig(std::string(MANIFOLD_SOURCE_DIR) + "/config/sim.yaml");
  ASSERT_TRUE(shipped.ok());
  EXPECT_EQ(shipped->WireDialect(), usarsim::Dialect::kUdk);
  for (const char* bad : {"sim: {dialect: ut3}", "sim: {laser: {name: 'two words'}}",
                          "sim: {server: {max_connections: -1}}"}) {
    EXPECT_FALSE(LoadSimConfig(WriteTemp("g.yaml", bad)).ok()) << bad;
  }
}

TEST(SimConfigTest, ApplyLeavesOptionsUnchangedOnError) {
  sim::SimOptions o;
  const YAML::Node node = YAML::Load("{laser: {rate_hz: 9}, odometry: {bogus: 1}}");
  EXPECT_FALSE(ApplySimConfig(node, "x", &o).ok());
  EXPECT_NEAR(o.laser.rate_hz, 5.0, 1e-12);
}

}  // namespace
}  // namespace manifold::config

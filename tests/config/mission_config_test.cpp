#include "config/mission_config.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "config/world_config.h"
#include "support/files.h"

namespace manifold::config {
namespace {

namespace fs = std::filesystem;

// A fresh folder per test; files written there are removed with it.
class MissionConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = manifold::testing::FreshTestDir("mission_config");
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
    return path.string();
  }

  fs::path dir_;
};

TEST_F(MissionConfigTest, DefaultsAreTheMissionDefaults) {
  const MissionConfig d = DefaultMissionConfig();
  EXPECT_EQ(d.host, "127.0.0.1");
  EXPECT_EQ(d.port, 3000);
  EXPECT_NEAR(d.duration_s, 300.0, 1e-12);
  EXPECT_TRUE(d.robots.empty());
  EXPECT_TRUE(d.slam_config_path.empty());
  EXPECT_NEAR(d.exploration.controller.max_speed_mps,
              DefaultMissionExploration().controller.max_speed_mps, 1e-12);
  EXPECT_NEAR(d.slam.map.max_range_m, DefaultSlamConfig().map.max_range_m, 1e-12);
  // Live robots have odometry and see each other: what the mission's SLAM settings leave to
  // the input is chosen so (ChooseForInput, as for a replay).
  const SlamConfig live = ChooseForInput(d.slam, {true, 4});
  EXPECT_EQ(live.slam.motion_prior, slam::MotionPrior::kOdometry);
  EXPECT_GT(live.slam.matcher.model.drop_blobs_narrower_than_m, 0.0);
  // The operator's web view: on, on loopback, port 8080 or the next free one, token generated.
  EXPECT_TRUE(d.web.enabled);
  EXPECT_EQ(d.web.host, "127.0.0.1");
  EXPECT_EQ(d.web.port, 8080);
  EXPECT_TRUE(d.web.port_fallback);
  EXPECT_TRUE(d.web.token.empty());
  EXPECT_EQ(d.web.max_viewers, 8);

  // An empty file and a file of comments are the defaults too.
  for (const char* text : {"", "# nothing here\n"}) {
    auto c = LoadMissionConfig(Write("empty.yaml", text));
    ASSERT_TRUE(c.ok()) << c.error().Message();
    EXPECT_EQ(c->port, d.port);
    EXPECT_EQ(c->robot_count, d.robot_count);
    EXPECT_EQ(c->reconnect, d.reconnect);
    EXPECT_NEAR(c->autosave_period_s, d.autosave_period_s, 1e-12);
    EXPECT_EQ(c->rfid_drop.max_tags, d.rfid_drop.max_tags);
  }
}

TEST_F(MissionConfigTest, ReadsAFullFile) {
  Write("slam/tuned.yaml", "slam: {new_node: {distance_m: 0.8}}\n");
  auto c = LoadMissionConfig(Write("missions/full.yaml", R"(
server: {host: sim.local, port: 3001}
duration_s: 120
autosave_period_s: 0
status_period_s: 2.5
stall_after_s: 1.5
max_wall_s: 400
slam_config: ../slam/tuned.yaml
reconnect: false
robot_count: 3
robots:
  - {name: Alpha, class: USARBot.P3AT, start: Start2}
  - {name: Bravo, location: [1.5, -2.0, 0.5]}
  - {name: Charlie}
rfid_drop: {enabled: false, every_m: 3, min_spacing_m: 1.5, max_tags: 7}
web: {enabled: false, host: 0.0.0.0, port: 9090, port_fallback: false, token: s3cr-et_1, max_viewers: 2}
exploration:
  replan_period_s: 2.0
  scan_turn_radps: 0.5
  controller: {max_speed_mps: 0.3, max_turn_radps: 0.9, safety_distance_m: 0.2, num_arcs: 7}
  cost_grid: {resolution_m: 0.2, unknown_is_traversable: true}
  frontier: {min_size_cells: 6, eight_neighbour_unknown: true}
  plan: {snap_radius_m: 0.4}
  assignment: {spread_radius_m: 5.0, share_frontiers: false}
)"));
  ASSERT_TRUE(c.ok()) << c.error().Message();
  EXPECT_EQ(c->host, "sim.local");
  EXPECT_EQ(c->port, 3001);
  EXPECT_NEAR(c->duration_s, 120.0, 1e-12);
  EXPECT_NEAR(c->autosave_period_s, 0.0, 1e-12);
  EXPECT_NEAR(c->status_period_s, 2.5, 1e-12);
  EXPECT_NEAR(c->stall_after_s, 1.5, 1e-12);
  EXPECT_NEAR(c->MaxWallS(), 400.0, 1e-12);
  EXPECT_NEAR(DefaultMissionConfig().MaxWallS(), 2.0 * 300.0 + 60.0, 1e-12);  // 0: auto
  EXPECT_FALSE(c->reconnect);
  EXPECT_EQ(c->robot_count, 3);
  EXPECT_EQ(c->slam_config_path, (dir_ / "slam/tuned.yaml").string());
  EXPECT_NEAR(c->slam.slam.new_node_distance_m, 0.8, 1e-12);

  ASSERT_EQ(c->robots.size(), 3u);
  EXPECT_EQ(c->robots[0].name, "Alpha");
  EXPECT_EQ(c->robots[0].class_name, "USARBot.P3AT");
  EXPECT_EQ(c->robots[0].start_tag.value_or(""), "Start2");
  EXPECT_FALSE(c->robots[0].world_T_start);
  EXPECT_EQ(c->robots[1].class_name, "USARBot.P2AT");
  ASSERT_TRUE(c->robots[1].world_T_start);
  EXPECT_NEAR(c->robots[1].world_T_start->x(), 1.5, 1e-12);
  EXPECT_NEAR(c->robots[1].world_T_start->y(), -2.0, 1e-12);
  EXPECT_NEAR(c->robots[1].world_T_start->theta(), 0.5, 1e-12);
  EXPECT_FALSE(c->robots[2].start_tag);
  EXPECT_FALSE(c->robots[2].world_T_start);

  EXPECT_FALSE(c->rfid_drop.enabled);
  EXPECT_NEAR(c->rfid_drop.every_m, 3.0, 1e-12);
  EXPECT_NEAR(c->rfid_drop.min_spacing_m, 1.5, 1e-12);
  EXPECT_EQ(c->rfid_drop.max_tags, 7);
  EXPECT_FALSE(c->web.enabled);
  EXPECT_EQ(c->web.host, "0.0.0.0");
  EXPECT_EQ(c->web.port, 9090);
  EXPECT_FALSE(c->web.port_fallback);
  EXPECT_EQ(c->web.token, "s3cr-et_1");
  EXPECT_EQ(c->web.max_viewers, 2);

  const auto& e = c->exploration;
  EXPECT_NEAR(e.replan_period_s, 2.0, 1e-12);
  EXPECT_NEAR(e.scan_turn_radps, 0.5, 1e-12);
  EXPECT_NEAR(e.controller.max_speed_mps, 0.3, 1e-12);
  EXPECT_NEAR(e.controller.max_turn_radps, 0.9, 1e-12);
  EXPECT_NEAR(e.controller.safety_distance_m, 0.2, 1e-12);
  EXPECT_EQ(e.controller.num_arcs, 7);
  EXPECT_NEAR(e.controller.lookahead_m, exploration::ControllerOptions{}.lookahead_m, 1e-12);
  EXPECT_NEAR(e.cost_grid.resolution_m, 0.2, 1e-12);
  EXPECT_TRUE(e.cost_grid.unknown_is_traversable);
  EXPECT_EQ(e.frontier.min_size_cells, 6);
  EXPECT_TRUE(e.frontier.eight_neighbour_unknown);
  EXPECT_NEAR(e.plan.snap_radius_m, 0.4, 1e-12);
  EXPECT_NEAR(e.assignment.spread_radius_m, 5.0, 1e-12);
  EXPECT_FALSE(e.assignment.share_frontiers);
}

TEST_F(MissionConfigTest, ErrorsNameTheFileAndTheKey) {
  Write("bad_slam.yaml", "slam: {matcher: {max_iterations: 0}}\n");
  struct Case {
    std::string text, where, what;
  } cases[] = {
      {"durations: 5\n", ": durations", "unknown key"},
      {"duration_s: 0\n", ": duration_s", "out of range"},
      {"duration_s: long\n", ": duration_s", "number"},
      {"reconnect: maybe\n", ": reconnect", "true or false"},
      {"robot_count: 0\n", ": robot_count", "out of range"},
      {"robot_count: 33\n", ": robot_count", "out of range"},
      {"robot_count: 2.5\n", ": robot_count", "integer"},
      {"server: {host: a, port: 70000}\n", ": server.port", "out of range"},
      {"server: {host: a, prot: 1}\n", ": server.prot", "unknown key"},
      {"server: {host: ''}\n", ": server.host", "empty host"},
      {"server: 127.0.0.1:3000\n", ": server", "expected a mapping"},
      {"rfid_drop: {every_m: 0}\n", ": rfid_drop.every_m", "out of range"},
      {"web: {port: 65536}\n", ": web.port", "out of range"},
      {"web: {max_viewers: 0}\n", ": web.max_viewers", "out of range"},
      {"web: {host: ''}\n", ": web.host", "empty host"},
      {"web: {token: 'a b'}\n", ": web.token", "letters, digits"},
      {"web: {token: 'a&b'}\n", ": web.token", "letters, digits"},
      {"web: {bind: 0.0.0.0}\n", ": web.bind", "unknown key"},
      {"exploration: {replan_period_s: -1}\n", ": exploration.replan_period_s", "out of range"},
      {"exploration: {controller: {max_speed: 1}}\n", ": exploration.controller.max_speed",
       "unknown key"},
      {"exploration: {controller: {safety_distance_m: 0.6}}\n", ": exploration.controller",
       "slow_distance_m"},
      {"exploration: {cost_grid: {resolution_m: 0}}\n", ": exploration.cost_grid.resolution_m",
       "out of range"},
      {"exploration: {frontier: {min_size_cells: x}}\n", ": exploration.frontier.min_size_cells",
       "integer"},
      {"exploration: {planner: {}}\n", ": exploration.planner", "unknown key"},
      {"slam_config: no_such.yaml\n", ": slam_config", "cannot open file"},
      {"slam_config: bad_slam.yaml\n", ": slam_config", "out of range"},
      {"slam_config: ''\n", ": slam_config", "empty path"},
      {"robots: {name: A}\n", ": robots", "expected a list"},
      {"robots: [Alpha]\n", ": robots[0]", "expected a mapping"},
      {"robots: [{class: USARBot.P2AT}]\n", ": robots[0]", "missing key 'name'"},
      {"robots: [{name: A}, {name: B}, {name: 'C D'}]\n", ": robots[2].name", "space"},
      {"robots: [{name: 'A{'}]\n", ": robots[0].name", "brace"},
      {"robots: [{name: A}, {name: A}]\n", ": robots[1].name", "already used by robots[0]"},
      {"robots: [{name: a/b}, {name: a_b}]\n", ": robots[1].name",
       "robots[0]'s 'a/b' make the same file name 'a_b'"},
      {"robots: [{name: " + std::string(300, 'n') + "}]\n", ": robots[0].name",
       "300 bytes long"},
      {"robots: [{name: A, class: USARBot.ATRVJr}]\n", ": robots[0].class", "not one of"},
      {"robots: [{name: A, start: S1}, {name: B}, {name: C, start: S2, location: [0, 0, 0]}]\n",
       ": robots[2].start", "not both"},
      {"robots: [{name: A, start: S1}, {name: B, start: S1}]\n", ": robots[1].start",
       "already used by robots[0]"},
      {"robots: [{name: A, location: [1, 2]}]\n", ": robots[0].location", "[x, y, yaw]"},
      {"robots: [{name: A, location: [1, 2, north]}]\n", ": robots[0].location[2]", "number"},
      {"robots: [{name: A, colour: red}]\n", ": robots[0].colour", "unknown key"},
      {"robot_count: 3\nrobots: [{name: A}, {name: B}]\n", ": robot_count", "disagrees"},
      {"- 1\n- 2\n", "", "expected a mapping"},
      {"server: {host: [1\n", "", "YAML syntax error"},
  };
  int i = 0;
  for (const auto& k : cases) {
    const std::string path = Write("bad" + std::to_string(i++) + ".yaml", k.text);
    auto c = LoadMissionConfig(path);
    ASSERT_FALSE(c.ok()) << k.text;
    const std::string msg = c.error().Message();
    EXPECT_EQ(c.error().where.rfind(path, 0), 0u) << k.text << " -> " << msg;
    EXPECT_NE(c.error().where.find(path + k.where), std::string::npos) << k.text << " -> " << msg;
    EXPECT_NE(msg.find(k.what), std::string::npos) << k.text << " -> " << msg;
  }
  EXPECT_FALSE(LoadMissionConfig((dir_ / "no_such_mission.yaml").string()).ok());
}

TEST_F(MissionConfigTest, RobotCountFollowsTheRobotsListed) {
  auto listed =
      LoadMissionConfig(Write("listed.yaml", "robots: [{name: A}, {name: B}, {name: C}]\n"));
  ASSERT_TRUE(listed.ok()) << listed.error().Message();
  EXPECT_EQ(listed->robot_count, 3);
  auto counted = LoadMissionConfig(Write("counted.yaml", "robot_count: 5\nrobots: []\n"));
  ASSERT_TRUE(counted.ok()) << counted.error().Message();
  EXPECT_EQ(counted->robot_count, 5);
  EXPECT_TRUE(counted->robots.empty());
}

TEST(MissionConfig, ShippedMissionsLoadAndStartAtTheirWorldsStartPoses) {
  const std::string root = MANIFOLD_SOURCE_DIR;
  struct Shipped {
    const char* mission;
    const char* world;
    std::size_t robots;
    double duration_s;
  } shipped[] = {{"office-4", "office", 4, 300.0},
                 {"large-8", "large", 8, 600.0},
                 {"testroom-2", "testroom", 2, 60.0}};
  for (const auto& s : shipped) {
    const std::string path = root + "/config/missions/" + s.mission + ".yaml";
    auto c = LoadMissionConfig(path);
    ASSERT_TRUE(c.ok()) << c.error().Message();
    EXPECT_EQ(c->robots.size(), s.robots) << path;
    EXPECT_NEAR(c->duration_s, s.duration_s, 1e-9) << path;
    EXPECT_EQ(c->host, "127.0.0.1") << path;
    EXPECT_EQ(c->port, 3000) << path;
    auto world = LoadWorld(root + "/maps/" + s.world + "/world.yaml");
    ASSERT_TRUE(world.ok()) << world.error().Message();
    std::set<std::string> tags;
    for (const auto& p : world->start_poses) tags.insert(p.tag);
    for (const auto& r : c->robots) {
      ASSERT_TRUE(r.start_tag) << path << " " << r.name;
      EXPECT_TRUE(tags.count(*r.start_tag)) << path << " " << r.name << " " << *r.start_tag;
    }
  }
  auto office = LoadMissionConfig(root + "/config/missions/office-4.yaml");
  ASSERT_TRUE(office.ok());
  EXPECT_EQ(office->robots[0].name, "Alpha");
  EXPECT_EQ(office->robots[3].name, "Delta");
  EXPECT_NEAR(office->autosave_period_s, 30.0, 1e-12);
  EXPECT_EQ(office->slam_config_path,
            fs::path(root + "/config/missions/slam-live.yaml").lexically_normal().string());
  // The office mission's SLAM file states the built-in mission defaults, every key.
  EXPECT_EQ(WriteSlamConfig(office->slam), WriteSlamConfig(DefaultMissionSlamConfig()));
}

TEST(MissionConfig, ParsesHostPort) {
  std::string host;
  std::uint16_t port = 0;
  ASSERT_TRUE(ParseHostPort("127.0.0.1:3000", &host, &port).ok());
  EXPECT_EQ(host, "127.0.0.1");
  EXPECT_EQ(port, 3000);
  ASSERT_TRUE(ParseHostPort("sim.local:65535", &host, &port).ok());
  EXPECT_EQ(host, "sim.local");
  EXPECT_EQ(port, 65535);
  ASSERT_TRUE(ParseHostPort("[::1]:1", &host, &port).ok());
  EXPECT_EQ(host, "::1");
  EXPECT_EQ(port, 1);
  for (const char* bad : {"", "127.0.0.1", "127.0.0.1:", ":3000", "host:0", "host:65536",
                          "host:30a0", "host:-1", "host:999999", "a b:3000"}) {
    host = "unchanged";
    const Status s = ParseHostPort(bad, &host, &port);
    ASSERT_FALSE(s.ok()) << bad;
    EXPECT_NE(s.error().Message().find("'" + std::string(bad) + "'"), std::string::npos)
        << s.error().Message();
    EXPECT_EQ(host, "unchanged") << bad;
  }
}

}  // namespace
}  // namespace manifold::config

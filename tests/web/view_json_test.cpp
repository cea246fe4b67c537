#include "web/view_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "web/json_reader.h"

namespace manifold::web {
namespace {

using geometry::Point2;
using geometry::SE2;

// A robot at (2, 1) facing +y, its laser 0.1 m ahead, seeing a wall at x = 5 over a 180 deg
// fan of 181 beams (about half of them reach it within 8 m).
RobotView TestRobot() {
  RobotView r;
  r.name = "Robot1";
  r.state = RobotState::kGoingToFrontier;
  r.detail = "frontier 3";
  r.world_T_robot = SE2(2.0, 1.0, std::numbers::pi / 2);
  for (int i = 0; i <= 100; ++i) r.trail_world.push_back({0.02 * i, 0.01 * i});
  r.goal_world = Point2{4.0, 4.5};
  r.slam_lag_s = 0.0421;
  r.queue_depth = 3;
  r.last_scan_age_s = 0.25;
  r.nodes = 17;
  r.distance_m = 12.345;
  r.component = 0;
  auto scan = std::make_shared<scan::LaserScan>();
  scan->angle_min_rad = -std::numbers::pi / 2;
  scan->angle_increment_rad = std::numbers::pi / 180;
  scan->range_min_m = 0.1;
  scan->range_max_m = 8.0;
  scan->robot_T_laser = SE2(0.1, 0.0, 0.0);
  const SE2 world_T_laser = *r.world_T_robot * scan->robot_T_laser;
  for (int i = 0; i < 181; ++i) {
    const double world_angle = world_T_laser.theta() + scan->BeamAngle(i);
    const double c = std::cos(world_angle);
    // The wall x = 5: range = (5 - x_laser) / cos(angle), no echo (max range) otherwise.
    const double range = c > 1e-6 ? (5.0 - world_T_laser.x()) / c : 100.0;
    scan->ranges_m.push_back(static_cast<float>(std::min(range, 8.0)));
  }
  r.scan = scan;
  return r;
}

View TestView() {
  View v;
  v.title = "office \"4\"";
  v.clock_s = 61.04;
  v.time_left_s = 238.96;
  v.robots.push_back(TestRobot());
  RobotView lost;
  lost.name = "Robot2";
  lost.state = RobotState::kLost;
  v.robots.push_back(lost);
  v.landmarks.push_back({LandmarkId{LandmarkType::kVictim, 7}, "Alice", {3.0, -1.5}});
  v.landmarks.push_back({LandmarkId{LandmarkType::kRfid, 12}, "12", {0.5, 0.25}});
  v.frontiers.push_back({{6.0, 2.0}, 1.2});
  for (int i = 0; i < 10; ++i) v.closures.push_back({{1.0 * i, 0.0}, {1.0 * i, 1.0}, "scan"});
  v.components.push_back({{"Robot1", "Robot2"}, 30});
  auto map = std::make_shared<MapImage>();
  map->revision = 9;
  map->width = 4;
  map->height = 3;
  map->cells.assign(12, kMapFree);
  v.map = map;
  return v;
}

const JsonValue& Get(const JsonValue& v, const char* key) {
  const JsonValue* found = v.Find(key);
  EXPECT_NE(found, nullptr) << key;
  static const JsonValue kNull;
  return found != nullptr ? *found : kNull;
}

double Number(const JsonValue& v, const char* key) {
  const double* n = Get(v, key).number();
  EXPECT_NE(n, nullptr) << key;
  return n != nullptr ? *n : NAN;
}

TEST(ViewJson, CarriesTheWholeView) {
  EncodeOptions options;
  options.max_closures = 4;
  auto parsed = ParseJson(EncodeView(TestView(), 42, options));
  ASSERT_TRUE(parsed.ok()) << parsed.error().Message();
  const JsonValue& v = *parsed;
  EXPECT_EQ(*Get(v, "type").string(), "view");
  EXPECT_NEAR(Number(v, "seq"), 42, 1e-9);
  EXPECT_EQ(*Get(v, "title").string(), "office \"4\"");
  EXPECT_NEAR(Number(v, "clock_s"), 61.0, 0.051);
  EXPECT_NEAR(Number(v, "time_left_s"), 239.0, 0.051);
  EXPECT_NEAR(Number(Get(v, "map"), "revision"), 9, 1e-9);

  const auto& robots = *Get(v, "robots").array();
  ASSERT_EQ(robots.size(), 2u);
  const JsonValue& r = robots[0];
  EXPECT_EQ(*Get(r, "state").string(), "going to frontier");
  EXPECT_EQ(*Get(r, "detail").string(), "frontier 3");
  const auto& pose = *Get(r, "pose").array();
  EXPECT_NEAR(*pose[0].number(), 2.0, 0.005);
  EXPECT_NEAR(*pose[1].number(), 1.0, 0.005);
  EXPECT_NEAR(*pose[2].number(), std::numbers::pi / 2, 0.0005);
  EXPECT_NEAR(*(*Get(r, "goal").array())[1].number(), 4.5, 0.005);
  EXPECT_NEAR(Number(r, "lag_s"), 0.042, 0.0005);
  EXPECT_NEAR(Number(r, "queue"), 3, 1e-9);
  EXPECT_NEAR(Number(r, "distance_m"), 12.3, 0.051);
  EXPECT_TRUE(*Get(r, "has_scan").bool_value());
  EXPECT_TRUE(Get(robots[1], "pose").is_null());
  EXPECT_EQ(*Get(robots[1], "state").string(), "lost");
  EXPECT_FALSE(*Get(robots[1], "has_scan").bool_value());

  const auto& landmarks = *Get(v, "landmarks").array();
  ASSERT_EQ(landmarks.size(), 2u);
  EXPECT_EQ(*Get(landmarks[0], "type").string(), "victim");
  EXPECT_NEAR(Number(landmarks[0], "id"), 7, 1e-9);
  EXPECT_EQ(*Get(landmarks[0], "label").string(), "Alice");
  EXPECT_EQ(*Get(landmarks[1], "type").string(), "rfid");
  // The newest closures are kept, and the total is told.
  const auto& closures = *Get(v, "closures").array();
  ASSERT_EQ(closures.size(), 4u);
  EXPECT_NEAR(*(*Get(closures[0], "a").array())[0].number(), 6.0, 0.005);
  EXPECT_NEAR(Number(v, "closures_total"), 10, 1e-9);
  EXPECT_EQ((*Get(v, "components").array()).size(), 1u);
  EXPECT_EQ((*Get(v, "frontiers").array()).size(), 1u);
}

TEST(ViewJson, ThinTrailKeepsEndsSpacingAndBudget) {
  std::vector<Point2> trail;
  for (int i = 0; i <= 1000; ++i) trail.push_back({0.01 * i, 0.0});  // 10 m, 1 cm steps
  const auto spaced = ThinTrail(trail, 0.0999, 1000);
  ASSERT_EQ(spaced.size(), 101u);  // every tenth point
  for (std::size_t i = 1; i < spaced.size(); ++i) {
    EXPECT_NEAR((spaced[i] - spaced[i - 1]).Norm(), 0.1, 1e-9);
  }
  EXPECT_NEAR(spaced.front().x, 0.0, 1e-12);
  EXPECT_NEAR(spaced.back().x, 10.0, 1e-12);  // the newest point is always there
  const auto budget = ThinTrail(trail, 0.0, 50);
  ASSERT_EQ(budget.size(), 50u);
  EXPECT_NEAR(budget.front().x, 0.0, 1e-12);
  EXPECT_NEAR(budget.back().x, 10.0, 1e-12);
  EXPECT_TRUE(ThinTrail({}, 0.1, 10).empty());
  EXPECT_EQ(ThinTrail(trail, 0.1, 1).size(), 1u);
}

TEST(ViewJson, ScanPointsLieOnTheWallInTheWorldFrame) {
  const RobotView robot = TestRobot();
  auto parsed = ParseJson(EncodeScan(robot, 5, {}));
  ASSERT_TRUE(parsed.ok());
  EXPECT_EQ(*Get(*parsed, "robot").string(), "Robot1");
  const auto& points = *Get(*parsed, "points").array();
  // Laser at (2, 1.1) facing +y: beam i points at i deg in the world; the wall x = 5, 3 m to
  // the right, is within 8 m for i <= acos(3 / 8) = 68 deg (beams 0..67).
  ASSERT_EQ(points.size() % 2, 0u);
  EXPECT_GE(points.size() / 2, 60u);
  EXPECT_LE(points.size() / 2, 72u);
  for (std::size_t k = 0; k < points.size(); k += 2) {
    EXPECT_NEAR(*points[k].number(), 5.0, 0.011) << "point " << k / 2;
  }
  RobotView no_scan = robot;
  no_scan.scan.reset();
  EXPECT_EQ(EncodeScan(no_scan, 5, {}), "");
}

TEST(ViewJson, MapFrameHasItsHeaderThenThePng) {
  MapImage image;
  image.revision = 3;
  image.width = 10;
  image.height = 5;
  image.resolution_m = 0.1;
  image.origin_world = {-1.5, 2.25};
  const std::string png = "PNGBYTES";
  const std::string frame = EncodeMapFrame(image, png);
  ASSERT_GE(frame.size(), 4u);
  std::uint32_t length = 0;
  for (int k = 0; k < 4; ++k)
    length |= static_cast<std::uint32_t>(static_cast<unsigned char>(frame[k])) << (8 * k);
  ASSERT_EQ(frame.size(), 4 + length + png.size());
  auto header = ParseJson(std::string_view(frame).substr(4, length));
  ASSERT_TRUE(header.ok()) << header.error().Message();
  EXPECT_EQ(*Get(*header, "type").string(), "map");
  EXPECT_NEAR(Number(*header, "width"), 10, 1e-9);
  EXPECT_NEAR(Number(*header, "resolution_m"), 0.1, 1e-9);
  EXPECT_NEAR(*(*Get(*header, "origin").array())[1].number(), 2.25, 1e-9);
  EXPECT_EQ(frame.substr(4 + length), png);
}

}  // namespace
}  // namespace manifold::web

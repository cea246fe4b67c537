#include "fake_station.h"

#include <cmath>
#include <numbers>

namespace manifold::web::testing {

namespace {

constexpr double kResolutionM = 0.05;
constexpr double kMarginM = 1.0;
constexpr double kStepS = 0.5;
constexpr double kTrailDtS = 0.2;

geometry::Point2 Centre(int robot, const ScriptOptions& o) {
  const int columns = std::max(1, static_cast<int>((o.room_width_m - 1.0) / 2.5));
  const int rows = std::max(1, static_cast<int>((o.room_height_m - 1.0) / 2.5));
  const int c = robot % columns, r = (robot / columns) % rows;
  return {1.75 + 2.5 * c, 1.75 + 2.5 * r};
}

geometry::SE2 PoseAt(int robot, double t, const ScriptOptions& o) {
  const geometry::Point2 centre = Centre(robot, o);
  const double phase = 0.4 * t + robot;  // 0.4 rad/s on a 1 m circle
  return {centre.x + std::cos(phase), centre.y + std::sin(phase), phase + std::numbers::pi / 2};
}

std::shared_ptr<const scan::LaserScan> CircleScan(int beams) {
  auto scan = std::make_shared<scan::LaserScan>();
  scan->angle_min_rad = -std::numbers::pi / 2;
  scan->angle_increment_rad = std::numbers::pi / std::max(1, beams - 1);
  scan->range_min_m = 0.1;
  scan->range_max_m = 20.0;
  for (int i = 0; i < beams; ++i) {
    scan->ranges_m.push_back(static_cast<float>(1.2 + 0.3 * std::sin(0.1 * i)));
  }
  return scan;
}

}  // namespace

std::shared_ptr<const MapImage> RoomMap(std::uint64_t revision, double width_m, double height_m) {
  auto map = std::make_shared<MapImage>();
  map->revision = revision;
  map->resolution_m = kResolutionM;
  map->origin_world = {-kMarginM, -kMarginM};
  map->width = static_cast<int>(std::lround((width_m + 2 * kMarginM) / kResolutionM));
  map->height = static_cast<int>(std::lround((height_m + 2 * kMarginM) / kResolutionM));
  map->cells.assign(static_cast<std::size_t>(map->width) * map->height, kMapUnknown);
  const int m = static_cast<int>(std::lround(kMarginM / kResolutionM));
  const int w = static_cast<int>(std::lround(width_m / kResolutionM));
  const int h = static_cast<int>(std::lround(height_m / kResolutionM));
  const int inner = m + w / 2;
  for (int y = m; y <= m + h; ++y) {
    for (int x = m; x <= m + w; ++x) {
      const bool outer = x < m + 3 || x > m + w - 3 || y < m + 3 || y > m + h - 3;
      const bool door = y > m + h / 2 - 10 && y < m + h / 2 + 10;
      const bool wall = outer || (std::abs(x - inner) <= 1 && !door);
      map->cells[static_cast<std::size_t>(y) * map->width + x] = wall ? kMapOccupied : kMapFree;
    }
  }
  return map;
}

geometry::SE2 ScriptedPose(int robot, int step, const ScriptOptions& options) {
  return PoseAt(robot, step * kStepS, options);
}

View ScriptedView(int step, const ScriptOptions& options, std::shared_ptr<const MapImage> map) {
  const double t = step * kStepS;
  View v;
  v.title = "scripted mission";
  v.clock_s = t;
  v.time_left_s = 300.0 - t;
  const auto scan = CircleScan(options.scan_beams);
  for (int i = 0; i < options.robots; ++i) {
    RobotView r;
    r.name = "Robot" + std::to_string(i + 1);
    r.state = static_cast<RobotState>(i % 9);
    r.detail = r.state == RobotState::kGoingToFrontier ? "frontier " + std::to_string(i) : "";
    r.world_T_robot = PoseAt(i, t, options);
    for (std::size_t k = options.trail_points; k > 0; --k) {
      r.trail_world.push_back(
          PoseAt(i, t - kTrailDtS * static_cast<double>(k), options).translation());
    }
    if (i % 2 == 0) r.goal_world = Centre(i, options) + geometry::Point2{1.0, 0.0};
    r.slam_lag_s = 0.01 * (i + 1);
    r.queue_depth = static_cast<std::size_t>(i % 3);
    r.last_scan_age_s = 0.2;
    r.nodes = static_cast<std::size_t>(10 + step);
    r.distance_m = 0.4 * t;
    r.component = i / 2;
    r.scan = scan;
    v.robots.push_back(std::move(r));
  }
  v.landmarks.push_back({LandmarkId{LandmarkType::kVictim, 1}, "Alice", {2.0, 6.5}});
  v.landmarks.push_back({LandmarkId{LandmarkType::kVictim, 2}, "Bob", {9.5, 1.0}});
  v.landmarks.push_back({LandmarkId{LandmarkType::kRfid, 17}, "17", {5.0, 4.0}});
  v.frontiers.push_back({{options.room_width_m - 0.5, options.room_height_m / 2}, 1.5});
  v.frontiers.push_back({{0.5, 0.5}, 0.8});
  v.closures.push_back({{1.0, 1.0}, {3.0, 2.5}, "scan"});
  v.closures.push_back({{5.0, 4.0}, {5.2, 4.1}, "rfid"});
  for (int i = 0; i < options.robots; i += 2) {
    ComponentView c;
    c.robots.push_back("Robot" + std::to_string(i + 1));
    if (i + 1 < options.robots) c.robots.push_back("Robot" + std::to_string(i + 2));
    c.nodes = static_cast<std::size_t>(20 + 2 * step);
    v.components.push_back(std::move(c));
  }
  v.map = std::move(map);
  return v;
}

ActionSink RecordingSink::sink() {
  return [this](const Action& action) -> Status {
    std::lock_guard<std::mutex> lock(mu_);
    actions_.push_back(action);
    return answer_;
  };
}

std::vector<Action> RecordingSink::actions() const {
  std::lock_guard<std::mutex> lock(mu_);
  return actions_;
}

void RecordingSink::set_answer(Status answer) {
  std::lock_guard<std::mutex> lock(mu_);
  answer_ = std::move(answer);
}

}  // namespace manifold::web::testing

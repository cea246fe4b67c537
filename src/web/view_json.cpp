#include "web/view_json.h"

#include <algorithm>
#include <cmath>

#include "web/json_writer.h"

namespace manifold::web {

namespace {

constexpr int kMetreDecimals = 2;
constexpr int kAngleDecimals = 3;
constexpr int kSecondDecimals = 2;

// Appends "key": (with a leading comma unless it opens the object).
void Key(std::string* out, const char* key, bool first = false) {
  if (!first) out->push_back(',');
  AppendJsonString(out, key);
  out->push_back(':');
}

void Num(std::string* out, const char* key, double v, int decimals = kSecondDecimals) {
  Key(out, key);
  AppendJsonNumber(out, v, decimals);
}

void Int(std::string* out, const char* key, long long v) {
  Key(out, key);
  AppendJsonInt(out, v);
}

void Str(std::string* out, const char* key, const std::string& v) {
  Key(out, key);
  AppendJsonString(out, v);
}

void Point(std::string* out, geometry::Point2 p) {
  out->push_back('[');
  AppendJsonNumber(out, p.x, kMetreDecimals);
  out->push_back(',');
  AppendJsonNumber(out, p.y, kMetreDecimals);
  out->push_back(']');
}

void Pose(std::string* out, const geometry::SE2& pose) {
  out->push_back('[');
  AppendJsonNumber(out, pose.x(), kMetreDecimals);
  out->push_back(',');
  AppendJsonNumber(out, pose.y(), kMetreDecimals);
  out->push_back(',');
  AppendJsonNumber(out, pose.theta(), kAngleDecimals);
  out->push_back(']');
}

// [x0,y0,x1,y1,...]
void FlatPoints(std::string* out, const std::vector<geometry::Point2>& points) {
  out->push_back('[');
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0) out->push_back(',');
    AppendJsonNumber(out, points[i].x, kMetreDecimals);
    out->push_back(',');
    AppendJsonNumber(out, points[i].y, kMetreDecimals);
  }
  out->push_back(']');
}

void Robot(std::string* out, const RobotView& r, const EncodeOptions& options) {
  out->push_back('{');
  Key(out, "name", true);
  AppendJsonString(out, r.name);
  Key(out, "state");
  AppendJsonString(out, ToString(r.state));
  Str(out, "detail", r.detail);
  Key(out, "pose");
  if (r.world_T_robot) {
    Pose(out, *r.world_T_robot);
  } else {
    out->append("null");
  }
  Key(out, "trail");
  FlatPoints(out, ThinTrail(r.trail_world, options.min_trail_spacing_m, options.max_trail_points));
  Key(out, "goal");
  if (r.goal_world) {
    Point(out, *r.goal_world);
  } else {
    out->append("null");
  }
  Num(out, "lag_s", r.slam_lag_s, 3);
  Int(out, "queue", static_cast<long long>(r.queue_depth));
  Num(out, "scan_age_s", r.last_scan_age_s, 1);
  Int(out, "nodes", static_cast<long long>(r.nodes));
  Num(out, "distance_m", r.distance_m, 1);
  Int(out, "dropped", static_cast<long long>(r.scans_dropped));
  Int(out, "component", r.component);
  Key(out, "has_scan");
  out->append(r.scan && r.world_T_robot ? "true" : "false");
  out->push_back('}');
}

void Landmarks(std::string* out, const std::vector<LandmarkView>& landmarks) {
  Key(out, "landmarks");
  out->push_back('[');
  for (std::size_t i = 0; i < landmarks.size(); ++i) {
    const LandmarkView& l = landmarks[i];
    if (i > 0) out->push_back(',');
    out->push_back('{');
    Key(out, "type", true);
    AppendJsonString(out, ToString(l.id.type));
    Int(out, "id", l.id.id);
    Str(out, "label", l.label);
    Key(out, "p");
    Point(out, l.world_p);
    out->push_back('}');
  }
  out->push_back(']');
}

void Frontiers(std::string* out, const std::vector<FrontierView>& frontiers, std::size_t max) {
  Key(out, "frontiers");
  out->push_back('[');
  const std::size_t n = std::min(frontiers.size(), max);
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) out->push_back(',');
    out->append("{\"p\":");
    Point(out, frontiers[i].world_p);
    Num(out, "size_m", frontiers[i].size_m, 1);
    out->push_back('}');
  }
  out->push_back(']');
}

void Closures(std::string* out, const std::vector<ClosureView>& closures, std::size_t max) {
  Key(out, "closures");
  out->push_back('[');
  const std::size_t first = closures.size() > max ? closures.size() - max : 0;
  for (std::size_t i = first; i < closures.size(); ++i) {
    if (i > first) out->push_back(',');
    out->append("{\"a\":");
    Point(out, closures[i].from_world);
    out->append(",\"b\":");
    Point(out, closures[i].to_world);
    Str(out, "kind", closures[i].kind);
    out->push_back('}');
  }
  out->push_back(']');
  Int(out, "closures_total", static_cast<long long>(closures.size()));
}

void Components(std::string* out, const std::vector<ComponentView>& components) {
  Key(out, "components");
  out->push_back('[');
  for (std::size_t i = 0; i < components.size(); ++i) {
    if (i > 0) out->push_back(',');
    out->append("{\"robots\":[");
    for (std::size_t k = 0; k < components[i].robots.size(); ++k) {
      if (k > 0) out->push_back(',');
      AppendJsonString(out, components[i].robots[k]);
    }
    out->push_back(']');
    Int(out, "nodes", static_cast<long long>(components[i].nodes));
    out->push_back('}');
  }
  out->push_back(']');
}

}  // namespace

std::vector<geometry::Point2> ThinTrail(const std::vector<geometry::Point2>& trail,
                                        double min_spacing_m, std::size_t max_points) {
  std::vector<geometry::Point2> kept;
  if (trail.empty() || max_points == 0) return kept;
  kept.reserve(std::min(trail.size(), 4 * max_points));
  const double min_sq = min_spacing_m * min_spacing_m;
  for (std::size_t i = 0; i < trail.size(); ++i) {
    const bool last = i + 1 == trail.size();
    if (kept.empty() || (trail[i] - kept.back()).SquaredNorm() >= min_sq) {
      kept.push_back(trail[i]);
    } else if (last) {
      kept.back() = trail[i];  // the newest point stands for the ones it replaces
    }
  }
  if (kept.size() <= max_points) return kept;
  if (max_points == 1) return {kept.back()};
  std::vector<geometry::Point2> sampled(max_points);
  const double step = static_cast<double>(kept.size() - 1) / static_cast<double>(max_points - 1);
  for (std::size_t k = 0; k < max_points; ++k) {
    sampled[k] = kept[static_cast<std::size_t>(std::lround(static_cast<double>(k) * step))];
  }
  return sampled;
}

std::string EncodeView(const View& view, std::uint64_t sequence, const EncodeOptions& options) {
  std::string out;
  out.reserve(1024 + view.robots.size() * (256 + 16 * options.max_trail_points));
  out.append("{\"type\":\"view\"");
  Int(&out, "seq", static_cast<long long>(sequence));
  Str(&out, "title", view.title);
  Str(&out, "mode", view.mode);
  Num(&out, "clock_s", view.clock_s, 1);
  Num(&out, "time_left_s", view.time_left_s, 1);
  Num(&out, "speed", view.replay_speed, 2);
  Key(&out, "ended");
  out.append(view.ended ? "true" : "false");
  Key(&out, "map");
  if (view.map && !view.map->empty()) {
    out.append("{\"revision\":");
    AppendJsonInt(&out, static_cast<long long>(view.map->revision));
    out.push_back('}');
  } else {
    out.append("null");
  }
  Key(&out, "robots");
  out.push_back('[');
  for (std::size_t i = 0; i < view.robots.size(); ++i) {
    if (i > 0) out.push_back(',');
    Robot(&out, view.robots[i], options);
  }
  out.push_back(']');
  Landmarks(&out, view.landmarks);
  Frontiers(&out, view.frontiers, options.max_frontiers);
  Closures(&out, view.closures, options.max_closures);
  Components(&out, view.components);
  out.push_back('}');
  return out;
}

std::string EncodeScan(const RobotView& robot, std::uint64_t sequence,
                       const EncodeOptions& options) {
  if (!robot.scan || !robot.world_T_robot) return {};
  const scan::LaserScan& scan = *robot.scan;
  const geometry::SE2 world_T_laser = *robot.world_T_robot * scan.robot_T_laser;
  // Every beam with an echo, evenly decimated to the budget.
  std::size_t stride = 1;
  if (options.max_scan_points > 0 && scan.ranges_m.size() > options.max_scan_points) {
    stride = (scan.ranges_m.size() + options.max_scan_points - 1) / options.max_scan_points;
  }
  std::vector<geometry::Point2> points;
  points.reserve(scan.ranges_m.size() / stride + 1);
  for (std::size_t i = 0; i < scan.ranges_m.size(); i += stride) {
    if (!scan.Valid(i) || scan.ranges_m[i] >= 0.999 * scan.range_max_m) continue;
    const double a = scan.BeamAngle(i), r = scan.ranges_m[i];
    points.push_back(world_T_laser * geometry::Point2{r * std::cos(a), r * std::sin(a)});
  }
  std::string out = "{\"type\":\"scan\"";
  Int(&out, "seq", static_cast<long long>(sequence));
  Str(&out, "robot", robot.name);
  Key(&out, "pose");
  Pose(&out, *robot.world_T_robot);
  Key(&out, "points");
  FlatPoints(&out, points);
  out.push_back('}');
  return out;
}

std::string EncodeMapFrame(const MapImage& image, const std::string& png) {
  std::string header = "{\"type\":\"map\"";
  Int(&header, "revision", static_cast<long long>(image.revision));
  Int(&header, "width", image.width);
  Int(&header, "height", image.height);
  Num(&header, "resolution_m", image.resolution_m, 4);
  Key(&header, "origin");
  header.push_back('[');
  AppendJsonNumber(&header, image.origin_world.x, 3);
  header.push_back(',');
  AppendJsonNumber(&header, image.origin_world.y, 3);
  header.append("]}");
  std::string out;
  out.reserve(4 + header.size() + png.size());
  const auto n = static_cast<std::uint32_t>(header.size());
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((n >> (8 * k)) & 0xFF));
  out.append(header);
  out.append(png);
  return out;
}

}  // namespace manifold::web

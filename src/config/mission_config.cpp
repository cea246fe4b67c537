#include "config/mission_config.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>

#include "config/yaml_fields.h"
#include "io/atomic_file.h"
#include "io/session_log.h"

namespace manifold::config {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxRobots = 32;

Section ControllerSection(exploration::ControllerOptions& c) {
  return Section{{{"wheel_radius_m", &c.wheel_radius_m, 0.0, 2.0, true},
                  {"wheel_separation_m", &c.wheel_separation_m, 0.0, 5.0, true},
                  {"max_wheel_speed_radps", &c.max_wheel_speed_radps, 0.0, 100.0, true},
                  {"max_speed_mps", &c.max_speed_mps, 0.0, 10.0, true},
                  {"max_turn_radps", &c.max_turn_radps, 0.0, 10.0, true},
                  {"lookahead_m", &c.lookahead_m, 0.0, 10.0, true},
                  {"goal_tolerance_m", &c.goal_tolerance_m, 0.0, 10.0, true},
                  {"rotate_in_place_rad", &c.rotate_in_place_rad, 0.0, kPi},
                  {"robot_radius_m", &c.robot_radius_m, 0.0, 3.0, true},
                  {"safety_distance_m", &c.safety_distance_m, 0.0, 5.0},
                  {"slow_distance_m", &c.slow_distance_m, 0.0, 10.0},
                  {"arc_horizon_s", &c.arc_horizon_s, 0.0, 10.0, true},
                  {"min_arc_length_m", &c.min_arc_length_m, 0.0, 10.0},
                  {"num_arcs", &c.num_arcs, 1, 101},
                  {"obstacle_range_m", &c.obstacle_range_m, 0.0, 100.0, true},
                  {"stuck_window_s", &c.stuck_window_s, 0.0, 600.0, true},
                  {"stuck_progress_m", &c.stuck_progress_m, 0.0, 10.0},
                  {"recovery_backup_s", &c.recovery_backup_s, 0.0, 60.0},
                  {"recovery_backup_mps", &c.recovery_backup_mps, 0.0, 10.0},
                  {"recovery_turn_s", &c.recovery_turn_s, 0.0, 60.0},
                  {"recovery_turn_radps", &c.recovery_turn_radps, 0.0, 10.0}},
                 {}};
}

Section ExplorationSection(exploration::ExplorerOptions& e) {
  auto& g = e.cost_grid;
  Section cost_grid{{{"resolution_m", &g.resolution_m, 0.0, 10.0, true},
                     {"robot_radius_m", &g.robot_radius_m, 0.0, 3.0},
                     {"inflation_margin_m", &g.inflation_margin_m, 0.0, 3.0},
                     {"penalty_distance_m", &g.penalty_distance_m, 0.0, 10.0},
                     {"penalty_weight", &g.penalty_weight, 0.0, 1000.0},
                     {"unknown_is_traversable", &g.unknown_is_traversable}},
                    {}};
  auto& f = e.frontier;
  Section frontier{{{"eight_neighbour_unknown", &f.eight_neighbour_unknown},
                    {"min_size_cells", &f.min_size_cells, 1, 100000},
                    {"min_size_m", &f.min_size_m, 0.0, 100.0},
                    {"goal_search_radius_m", &f.goal_search_radius_m, 0.0, 10.0}},
                   {}};
  Section plan{{{"snap_radius_m", &e.plan.snap_radius_m, 0.0, 10.0}}, {}};
  auto& a = e.assignment;
  Section assignment{{{"gain_per_m", &a.gain_per_m, 0.0, 1000.0},
                      {"max_gain_m", &a.max_gain_m, 0.0, 1e6},
                      {"spread_radius_m", &a.spread_radius_m, 0.0, 1000.0},
                      {"spread_penalty_m", &a.spread_penalty_m, 0.0, 1e6},
                      {"share_frontiers", &a.share_frontiers}},
                     {}};
  return Section{{{"replan_period_s", &e.replan_period_s, 0.0, 3600.0, true},
                  {"retry_period_s", &e.retry_period_s, 0.0, 3600.0, true},
                  {"blacklist_radius_m", &e.blacklist_radius_m, 0.0, 100.0},
                  {"max_recoveries_per_goal", &e.max_recoveries_per_goal, 1, 1000},
                  {"current_goal_bonus_m", &e.current_goal_bonus_m, 0.0, 1000.0},
                  {"goal_explored_radius_m", &e.goal_explored_radius_m, 0.0, 10.0},
                  {"scan_turn_radps", &e.scan_turn_radps, 0.0, 10.0, true}},
                 {{"controller", ControllerSection(e.controller)},
                  {"cost_grid", cost_grid},
                  {"frontier", frontier},
                  {"plan", plan},
                  {"assignment", assignment}}};
}

// `location: [x, y, yaw]`, world frame, metres and radians.
Result<geometry::SE2> ReadLocation(const YAML::Node& node, const std::string& where) {
  if (!node.IsSequence() || node.size() != 3) return Error{"expected [x, y, yaw]", where};
  double v[3] = {0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < 3; ++i) {
    auto d = ReadYamlDouble(node[i], where + "[" + std::to_string(i) + "]");
    if (!d) return d.error();
    v[i] = *d;
  }
  return geometry::SE2(v[0], v[1], v[2]);
}

Status CheckRobot(const MissionRobot& robot, const std::string& where, bool has_name) {
  if (!has_name) return Error{"missing key 'name'", where};
  if (Status s = io::ValidateRobotName(robot.name); !s) return s.error().In(where + ".name");
  // The name travels in an INIT segment, {Name ...}, which cannot hold a brace.
  if (robot.name.find_first_of("{}") != std::string::npos) {
    return Error{"robot name '" + robot.name + "' holds a brace", where + ".name"};
  }
  if (robot.start_tag && robot.world_T_start) {
    return Error{"give start or location, not both", where + ".start"};
  }
  if (robot.start_tag && robot.start_tag->empty()) {
    return Error{"empty start tag", where + ".start"};
  }
  return OkStatus();
}

// One entry of `robots:`: {name, class, start | location}.
Result<MissionRobot> ReadRobot(const YAML::Node& node, const std::string& where) {
  if (!node.IsMap()) return Error{"expected a mapping {name, class, start | location}", where};
  MissionRobot robot;
  std::string start;
  const std::vector<Field> fields{
      {"name", &robot.name},
      {"class", &robot.class_name, 0, 0, false, {"USARBot.P2AT", "USARBot.P3AT"}},
      {"start", &start}};
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    const std::string at = where + "." + key;
    if (key == "location") {
      auto pose = ReadLocation(kv.second, at);
      if (!pose) return pose.error();
      robot.world_T_start = *pose;
      continue;
    }
    const Field* field = nullptr;
    for (const Field& f : fields) field = key == f.key ? &f : field;
    if (field == nullptr) return Error{"unknown key '" + key + "'", at};
    if (Status s = ReadField(*field, kv.second, at); !s) return s.error();
    if (key == "start") robot.start_tag = start;
  }
  if (Status s = CheckRobot(robot, where, static_cast<bool>(node["name"])); !s) return s.error();
  return robot;
}

// Unique after sanitising: the outputs are named by io::SafeFileName ('a/b' and 'a_b').
Status CheckFileNames(const std::vector<MissionRobot>& robots, const std::string& where) {
  std::vector<std::string> names;
  for (const MissionRobot& r : robots) names.push_back(r.name);
  const std::optional<io::FileNameClash> clash = io::FindFileNameClash(names);
  if (!clash) return OkStatus();
  const std::string at = where + "[" + std::to_string(clash->index) + "].name";
  const std::string& name = names[clash->index];
  const std::string& other = names[clash->earlier];
  const std::string earlier = "robots[" + std::to_string(clash->earlier) + "]";
  if (other == name) return Error{"robot name '" + name + "' is already used by " + earlier, at};
  return Error{"robot name '" + name + "' and " + earlier + "'s '" + other +
                   "' make the same file name '" + clash->file + "'",
               at};
}

// The whole `robots:` list: unique names, no start tag given twice.
Result<std::vector<MissionRobot>> ReadRobots(const YAML::Node& node, const std::string& where) {
  if (!node.IsSequence()) return Error{"expected a list of robots", where};
  if (node.size() > static_cast<std::size_t>(kMaxRobots)) {
    return Error{"more than " + std::to_string(kMaxRobots) + " robots", where};
  }
  std::vector<MissionRobot> robots;
  std::map<std::string, std::size_t> tags;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string at = where + "[" + std::to_string(i) + "]";
    auto robot = ReadRobot(node[i], at);
    if (!robot) return robot.error();
    if (robot->start_tag) {
      if (const auto [it, fresh] = tags.emplace(*robot->start_tag, i); !fresh) {
        return Error{"start tag '" + *robot->start_tag + "' is already used by robots[" +
                         std::to_string(it->second) + "]",
                     at + ".start"};
      }
    }
    robots.push_back(std::move(*robot));
  }
  if (Status s = CheckFileNames(robots, where); !s) return s.error();
  return robots;
}

// `slam_config:` relative to the mission file's folder (absolute paths stay as they are).
Status ReadSlamConfig(const std::string& value, const std::string& mission_path,
                      const std::string& where, MissionConfig* c) {
  if (value.empty()) return Error{"empty path", where};
  const std::filesystem::path p(value);
  c->slam_config_path =
      p.is_absolute()
          ? p.string()
          : (std::filesystem::path(mission_path).parent_path() / p).lexically_normal().string();
  auto slam = LoadSlamConfig(c->slam_config_path);
  if (!slam) return slam.error().In(where);
  c->slam = *slam;
  return OkStatus();
}

}  // namespace

Section MissionConfigSection(MissionConfig& c, int& port, std::string& slam_config) {
  Section server{{{"host", &c.host}, {"port", &port, 1, 65535}}, {}};
  auto& r = c.rfid_drop;
  Section rfid{{{"enabled", &r.enabled},
                {"every_m", &r.every_m, 0.0, 1000.0, true},
                {"min_spacing_m", &r.min_spacing_m, 0.0, 1000.0},
                {"max_tags", &r.max_tags, 0, 100000}},
               {}};
  auto& w = c.web;
  Section web{{{"enabled", &w.enabled},
               {"host", &w.host},
               {"port", &w.port, 0, 65535},
               {"port_fallback", &w.port_fallback},
               {"token", &w.token},
               {"max_viewers", &w.max_viewers, 1, 256}},
              {}};
  return Section{{{"duration_s", &c.duration_s, 0.0, 1e7, true},
                  {"autosave_period_s", &c.autosave_period_s, 0.0, 1e7},
                  {"status_period_s", &c.status_period_s, 0.0, 86400.0, true},
                  {"stall_after_s", &c.stall_after_s, 0.0, 3600.0, true},
                  {"max_wall_s", &c.max_wall_s, 0.0, 1e8},
                  {"reconnect", &c.reconnect},
                  {"robot_count", &c.robot_count, 1, kMaxRobots},
                  {"slam_config", &slam_config}},
                 {{"server", server},
                  {"rfid_drop", rfid},
                  {"web", web},
                  {"exploration", ExplorationSection(c.exploration)}},
                 {"robots"}};
}

std::string WriteMissionConfig(const MissionConfig& config) {
  MissionConfig c = config;
  int port = c.port;
  std::string slam_config = c.slam_config_path;
  Section section = MissionConfigSection(c, port, slam_config);
  if (slam_config.empty()) {  // the built-in SLAM defaults: no file to name
    std::erase_if(section.fields,
                  [](const Field& f) { return std::string(f.key) == "slam_config"; });
  }
  return WriteSection(section);
}

namespace {

// Checks between keys, once everything is read.
Status CheckMission(const YAML::Node& root, const std::string& path, const MissionConfig& c) {
  if (c.host.empty()) return Error{"empty host", path + ": server.host"};
  if (c.web.host.empty()) return Error{"empty host", path + ": web.host"};
  if (Status s = CheckWebToken(c.web.token); !s) return s.error().In(path + ": web.token");
  if (!c.robots.empty() && root["robot_count"] &&
      static_cast<std::size_t>(c.robot_count) != c.robots.size()) {
    return Error{"robot_count " + std::to_string(c.robot_count) + " disagrees with the " +
                     std::to_string(c.robots.size()) + " robots listed",
                 path + ": robot_count"};
  }
  const auto& ctl = c.exploration.controller;
  if (ctl.slow_distance_m < ctl.safety_distance_m) {
    return Error{"slow_distance_m must not be below safety_distance_m",
                 path + ": exploration.controller"};
  }
  return OkStatus();
}

}  // namespace

MissionConfig DefaultMissionConfig() { return MissionConfig{}; }

Result<MissionConfig> LoadMissionConfig(const std::string& yaml_path) {
  auto loaded = LoadYamlFile(yaml_path);
  if (!loaded) return loaded.error();
  const YAML::Node& root = *loaded;
  MissionConfig c = DefaultMissionConfig();
  try {
    if (root.IsNull()) return c;
    if (!root.IsMap()) return Error{"expected a mapping of mission keys", yaml_path};
    std::string slam_config;
    int port = c.port;
    if (Status s = ReadSection(root, yaml_path, MissionConfigSection(c, port, slam_config)); !s) {
      return s.error();
    }
    c.port = static_cast<std::uint16_t>(port);
    if (root["robots"]) {
      auto robots = ReadRobots(root["robots"], yaml_path + ": robots");
      if (!robots) return robots.error();
      c.robots = std::move(*robots);
    }
    if (root["slam_config"]) {
      const std::string at = yaml_path + ": slam_config";
      if (Status s = ReadSlamConfig(slam_config, yaml_path, at, &c); !s) return s.error();
    }
    if (Status s = CheckMission(root, yaml_path, c); !s) return s.error();
    if (!c.robots.empty()) c.robot_count = static_cast<int>(c.robots.size());
  } catch (const YAML::Exception& e) {
    return Error{e.what(), yaml_path};
  }
  return c;
}

Status CheckWebToken(const std::string& token) {
  // It travels in URLs (?token=...): URL-safe characters only.
  if (token.find_first_not_of(
          "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-._~") !=
      std::string::npos) {
    return Error{"a token of letters, digits and -._~ only", ""};
  }
  return OkStatus();
}

Status ParseHostPort(const std::string& text, std::string* host, std::uint16_t* port) {
  const Error bad{"'" + text + "' is not HOST:PORT (port 1..65535)", ""};
  const std::size_t colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) return bad;
  std::string h = text.substr(0, colon);
  // "[::1]:3000": an IPv6 address in brackets.
  if (h.size() > 2 && h.front() == '[' && h.back() == ']') h = h.substr(1, h.size() - 2);
  if (h.find_first_of("[] \t") != std::string::npos) return bad;
  const std::string digits = text.substr(colon + 1);
  if (digits.size() > 5 || digits.find_first_not_of("0123456789") != std::string::npos) return bad;
  const int p = std::stoi(digits);
  if (p < 1 || p > 65535) return bad;
  *host = h;
  *port = static_cast<std::uint16_t>(p);
  return OkStatus();
}

}  // namespace manifold::config

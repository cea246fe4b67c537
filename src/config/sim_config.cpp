#include "config/sim_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <vector>

#include "config/yaml_fields.h"

namespace manifold::config {

Section SimOptionsSection(sim::SimOptions& o) {
  const double kPi = 3.14159265358979;
  const std::vector<std::pair<const char*, std::vector<Field>>> sections = {
      {"server",
       {{"max_connections", &o.server.max_connections, 0.0, 100000.0},
        {"idle_timeout_s", &o.server.idle_timeout_s, 0.0, 1e6},
        {"write_per_line", &o.server.write_per_line},
        {"spawn_delay_s", &o.server.spawn_delay_s, 0.0, 60.0}}},
      {"robot",
       {{"wheel_radius_m", &o.robot.wheel_radius_m, 0.0, 2.0, true},
        {"wheel_separation_m", &o.robot.wheel_separation_m, 0.0, 5.0, true},
        {"max_wheel_spin_rad_s", &o.robot.max_wheel_spin_rad_s, 0.0, 100.0, true},
        {"radius_m", &o.robot.radius_m, 0.0, 3.0, true},
        {"battery_life_s", &o.robot.battery_life_s, 0.0, 1e7}}},
      {"status", {{"rate_hz", &o.status.rate_hz, 0.0, 100.0}}},
      {"laser",
       {{"enabled", &o.laser.enabled},
        {"name", &o.laser.name},
        {"rate_hz", &o.laser.rate_hz, 0.0, 100.0},
        {"fov_rad", &o.laser.fov_rad, 0.0, 2.0 * kPi, true},
        {"resolution_rad", &o.laser.resolution_rad, 0.0005, 1.0},
        {"min_range_m", &o.laser.min_range_m, 0.0, 100.0},
        {"max_range_m", &o.laser.max_range_m, 0.0, 200.0, true},
        {"noise_sigma_m", &o.laser.noise_sigma_m, 0.0, 1.0},
        {"mount_x_m", &o.laser.mount_x_m, -3.0, 3.0},
        {"mount_y_m", &o.laser.mount_y_m, -3.0, 3.0},
        {"mount_yaw_rad", &o.laser.mount_yaw_rad, -kPi, kPi}}},
      {"odometry",
       {{"enabled", &o.odometry.enabled},
        {"name", &o.odometry.name},
        {"rate_hz", &o.odometry.rate_hz, 0.0, 100.0},
        {"slip_sigma_sqrt_m", &o.odometry.slip_sigma_sqrt_m, 0.0, 1.0}}},
      {"ins",
       {{"enabled", &o.ins.enabled},
        {"name", &o.ins.name},
        {"rate_hz", &o.ins.rate_hz, 0.0, 100.0},
        {"translation_sigma_sqrt_m", &o.ins.translation_sigma_sqrt_m, 0.0, 1.0},
        {"yaw_sigma_sqrt_s", &o.ins.yaw_sigma_sqrt_s, 0.0, 1.0},
        {"yaw_bias_sigma_rad_s", &o.ins.yaw_bias_sigma_rad_s, 0.0, 1.0}}},
      {"ground_truth",
       {{"enabled", &o.ground_truth.enabled},
        {"name", &o.ground_truth.name},
        {"rate_hz", &o.ground_truth.rate_hz, 0.0, 100.0}}},
      {"rfid",
       {{"enabled", &o.rfid.enabled},
        {"name", &o.rfid.name},
        {"rate_hz", &o.rfid.rate_hz, 0.0, 100.0},
        {"range_m", &o.rfid.range_m, 0.0, 100.0},
        {"location_sigma_m", &o.rfid.location_sigma_m, 0.0, 10.0}}},
      {"victim",
       {{"enabled", &o.victim.enabled},
        {"name", &o.victim.name},
        {"rate_hz", &o.victim.rate_hz, 0.0, 100.0},
        {"range_m", &o.victim.range_m, 0.0, 100.0},
        {"fov_rad", &o.victim.fov_rad, 0.0, 2.0 * kPi},
        {"location_sigma_m", &o.victim.location_sigma_m, 0.0, 10.0}}},
      {"victim_parts",
       {{"enabled", &o.victim_parts.enabled},
        {"name", &o.victim_parts.name},
        {"rate_hz", &o.victim_parts.rate_hz, 0.0, 100.0},
        {"range_m", &o.victim_parts.range_m, 0.0, 100.0},
        {"fov_rad", &o.victim_parts.fov_rad, 0.0, 2.0 * kPi},
        {"noise_sigma_per_m", &o.victim_parts.noise_sigma_per_m, 0.0, 1.0}}},
      {"releaser",
       {{"tags_per_robot", &o.releaser.tags_per_robot, 0.0, 100000.0},
        {"first_id", &o.releaser.first_id, 0.0, 1e15},
        {"per_run_ids", &o.releaser.per_run_ids}}},
  };
  Section root;
  root.fields.push_back({"physics_step_s", &o.physics_step_s, 0.0, 0.1, true});
  root.fields.push_back({"dialect", &o.dialect, 0, 0, false, {"udk", "ut2004"}});
  for (const auto& [name, fields] : sections) root.children.push_back({name, Section{fields, {}}});
  return root;
}

namespace {

Status ApplySections(const YAML::Node& node, const std::string& where, sim::SimOptions& o) {
  if (Status s = ReadSection(node, where, SimOptionsSection(o)); !s) return s;
  for (const std::string* name :
       {&o.laser.name, &o.odometry.name, &o.ins.name, &o.ground_truth.name, &o.rfid.name,
        &o.victim.name, &o.victim_parts.name}) {
    const bool token = !name->empty() && name->find_first_of(" \t{},\r\n") == std::string::npos;
    if (!token) return Error{"sensor name '" + *name + "' must be a word", where};
  }
  if (o.laser.min_range_m >= o.laser.max_range_m) {
    return Error{"laser min_range_m must be below max_range_m", where + ".laser"};
  }
  if (o.LaserBeams() > 4096)
    return Error{"too many laser beams (fov / resolution)", where + ".laser"};
  return OkStatus();
}

}  // namespace

Status ApplySimConfig(const YAML::Node& sim_section, const std::string& where,
                      sim::SimOptions* options) {
  sim::SimOptions o = *options;
  try {
    if (Status s = ApplySections(sim_section, where, o); !s) return s;
  } catch (const YAML::Exception& e) {
    return Error{e.what(), where};
  }
  *options = o;
  return OkStatus();
}

Result<sim::SimOptions> LoadSimConfig(const std::string& yaml_path) {
  auto loaded = LoadYamlFile(yaml_path);
  if (!loaded) return loaded.error();
  const YAML::Node& root = *loaded;
  if (!root.IsMap()) return Error{"expected a mapping with a 'sim' section", yaml_path};
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    if (key != "sim") return Error{"unknown key '" + key + "'", yaml_path + ": " + key};
  }
  sim::SimOptions options;
  if (root["sim"]) {
    if (Status s = ApplySimConfig(root["sim"], yaml_path + ": sim", &options); !s) {
      return s.error();
    }
  }
  return options;
}

std::string WriteSimConfig(const sim::SimOptions& options) {
  sim::SimOptions o = options;
  return WriteSection(Section{{}, {{"sim", SimOptionsSection(o)}}});
}

}  // namespace manifold::config

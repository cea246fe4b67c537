#include "io/sim_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <variant>
#include <vector>

namespace manifold::io {

Result<double> ReadYamlDouble(const YAML::Node& node, const std::string& where) {
  try {
    if (!node.IsScalar()) return Error{"expected a number", where};
    const double v = node.as<double>();
    if (!std::isfinite(v)) return Error{"expected a finite number", where};
    return v;
  } catch (const YAML::Exception&) {
    return Error{"expected a number, got '" + node.Scalar() + "'", where};
  }
}

Result<std::int64_t> ReadYamlInt(const YAML::Node& node, const std::string& where) {
  try {
    if (!node.IsScalar()) return Error{"expected an integer", where};
    return node.as<std::int64_t>();
  } catch (const YAML::Exception&) {
    return Error{"expected an integer, got '" + node.Scalar() + "'", where};
  }
}

Result<bool> ReadYamlBool(const YAML::Node& node, const std::string& where) {
  try {
    if (!node.IsScalar()) return Error{"expected true or false", where};
    return node.as<bool>();
  } catch (const YAML::Exception&) {
    return Error{"expected true or false, got '" + node.Scalar() + "'", where};
  }
}

Result<std::string> ReadYamlString(const YAML::Node& node, const std::string& where) {
  if (!node.IsScalar()) return Error{"expected a string", where};
  return node.Scalar();
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One configurable field: where its value goes and which range it may take.
struct Field {
  const char* key;
  std::variant<double*, bool*, int*, std::int64_t*> target;
  double lo = 0.0;
  double hi = kInf;
  bool lo_open = false;  // lo itself is out of range
};

Status ReadField(const Field& f, const YAML::Node& node, const std::string& where) {
  if (std::holds_alternative<bool*>(f.target)) {
    auto b = ReadYamlBool(node, where);
    if (!b) return b.error();
    *std::get<bool*>(f.target) = *b;
    return OkStatus();
  }
  double v = 0.0;
  if (std::holds_alternative<double*>(f.target)) {
    auto d = ReadYamlDouble(node, where);
    if (!d) return d.error();
    v = *d;
  } else {
    auto i = ReadYamlInt(node, where);
    if (!i) return i.error();
    v = static_cast<double>(*i);
  }
  if (v < f.lo || v > f.hi || (f.lo_open && v <= f.lo)) {
    return Error{"value " + node.Scalar() + " is out of range " + (f.lo_open ? "(" : "[") +
                     std::to_string(f.lo) + ", " + std::to_string(f.hi) + "]",
                 where};
  }
  if (auto* d = std::get_if<double*>(&f.target)) **d = v;
  if (auto* i = std::get_if<int*>(&f.target)) **i = static_cast<int>(v);
  if (auto* i = std::get_if<std::int64_t*>(&f.target)) **i = static_cast<std::int64_t>(v);
  return OkStatus();
}

Status ReadSection(const YAML::Node& node, const std::string& where,
                   const std::vector<Field>& fields) {
  if (!node.IsMap()) return Error{"expected a mapping", where};
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    const Field* field = nullptr;
    for (const Field& f : fields) {
      if (key == f.key) field = &f;
    }
    if (field == nullptr) return Error{"unknown key '" + key + "'", where + "." + key};
    if (Status s = ReadField(*field, kv.second, where + "." + key); !s) return s;
  }
  return OkStatus();
}

Status ApplySections(const YAML::Node& node, const std::string& where, sim::SimOptions& o) {
  const double kPi = 3.14159265358979;
  const std::vector<std::pair<const char*, std::vector<Field>>> sections = {
      {"robot",
       {{"wheel_radius_m", &o.robot.wheel_radius_m, 0.0, 2.0, true},
        {"wheel_separation_m", &o.robot.wheel_separation_m, 0.0, 5.0, true},
        {"max_wheel_spin_rad_s", &o.robot.max_wheel_spin_rad_s, 0.0, 100.0, true},
        {"radius_m", &o.robot.radius_m, 0.0, 3.0, true},
        {"battery_life_s", &o.robot.battery_life_s, 0.0, 1e7}}},
      {"status", {{"rate_hz", &o.status.rate_hz, 0.0, 100.0}}},
      {"laser",
       {{"rate_hz", &o.laser.rate_hz, 0.0, 100.0},
        {"fov_rad", &o.laser.fov_rad, 0.0, 2.0 * kPi, true},
        {"resolution_rad", &o.laser.resolution_rad, 0.0005, 1.0},
        {"min_range_m", &o.laser.min_range_m, 0.0, 100.0},
        {"max_range_m", &o.laser.max_range_m, 0.0, 200.0, true},
        {"noise_sigma_m", &o.laser.noise_sigma_m, 0.0, 1.0},
        {"mount_x_m", &o.laser.mount_x_m, -3.0, 3.0},
        {"mount_y_m", &o.laser.mount_y_m, -3.0, 3.0},
        {"mount_yaw_rad", &o.laser.mount_yaw_rad, -kPi, kPi}}},
      {"odometry",
       {{"rate_hz", &o.odometry.rate_hz, 0.0, 100.0},
        {"slip_sigma_sqrt_m", &o.odometry.slip_sigma_sqrt_m, 0.0, 1.0}}},
      {"ins",
       {{"rate_hz", &o.ins.rate_hz, 0.0, 100.0},
        {"translation_sigma_sqrt_m", &o.ins.translation_sigma_sqrt_m, 0.0, 1.0},
        {"yaw_sigma_sqrt_s", &o.ins.yaw_sigma_sqrt_s, 0.0, 1.0},
        {"yaw_bias_sigma_rad_s", &o.ins.yaw_bias_sigma_rad_s, 0.0, 1.0}}},
      {"ground_truth", {{"rate_hz", &o.ground_truth.rate_hz, 0.0, 100.0}}},
      {"rfid",
       {{"rate_hz", &o.rfid.rate_hz, 0.0, 100.0},
        {"range_m", &o.rfid.range_m, 0.0, 100.0},
        {"location_sigma_m", &o.rfid.location_sigma_m, 0.0, 10.0}}},
      {"victim",
       {{"rate_hz", &o.victim.rate_hz, 0.0, 100.0},
        {"range_m", &o.victim.range_m, 0.0, 100.0},
        {"fov_rad", &o.victim.fov_rad, 0.0, 2.0 * kPi},
        {"location_sigma_m", &o.victim.location_sigma_m, 0.0, 10.0}}},
      {"victim_parts",
       {{"enabled", &o.victim_parts.enabled},
        {"rate_hz", &o.victim_parts.rate_hz, 0.0, 100.0},
        {"range_m", &o.victim_parts.range_m, 0.0, 100.0},
        {"fov_rad", &o.victim_parts.fov_rad, 0.0, 2.0 * kPi},
        {"noise_sigma_per_m", &o.victim_parts.noise_sigma_per_m, 0.0, 1.0}}},
      {"releaser",
       {{"tags_per_robot", &o.releaser.tags_per_robot, 0.0, 100000.0},
        {"first_id", &o.releaser.first_id, 0.0, 1e15}}},
  };
  if (!node.IsMap()) return Error{"expected a mapping", where};
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    const std::string at = where + "." + key;
    if (key == "physics_step_s") {
      const Field f{"physics_step_s", &o.physics_step_s, 0.0, 0.1, true};
      if (Status s = ReadField(f, kv.second, at); !s) return s;
      continue;
    }
    const std::vector<Field>* fields = nullptr;
    for (const auto& [name, fs] : sections) {
      if (key == name) fields = &fs;
    }
    if (fields == nullptr) return Error{"unknown key '" + key + "'", at};
    if (Status s = ReadSection(kv.second, at, *fields); !s) return s;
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
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_path);
  } catch (const YAML::BadFile&) {
    return Error{"cannot open file", yaml_path};
  } catch (const YAML::Exception& e) {
    return Error{std::string("YAML syntax error: ") + e.what(), yaml_path};
  }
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

}  // namespace manifold::io

// Loads the simulator core's options (sim::SimOptions) from config/sim.yaml, and from the
// optional `sim:` section of a world file, in one validating layer (STYLE.md practice 2):
// an unknown key, a value of the wrong type or out of range is an error naming the file and
// the key (e.g. "config/sim.yaml: sim.laser.rate_hz").
//
//   sim:
//     physics_step_s: 0.01
//     dialect: udk | ut2004
//     server: {max_connections, idle_timeout_s, write_per_line, spawn_delay_s}
//     robot: {wheel_radius_m, wheel_separation_m, max_wheel_spin_rad_s, radius_m, battery_life_s}
//     status: {rate_hz}
//     laser: {enabled, name, rate_hz, fov_rad, resolution_rad, min_range_m, max_range_m,
//             noise_sigma_m, mount_x_m, mount_y_m, mount_yaw_rad}
//     odometry: {enabled, name, rate_hz, slip_sigma_sqrt_m}
//     ins: {enabled, name, rate_hz, translation_sigma_sqrt_m, yaw_sigma_sqrt_s,
//           yaw_bias_sigma_rad_s}
//     ground_truth: {enabled, name, rate_hz}
//     rfid: {enabled, name, rate_hz, range_m, location_sigma_m}
//     victim: {enabled, name, rate_hz, range_m, fov_rad, location_sigma_m}
//     victim_parts: {enabled, name, rate_hz, range_m, fov_rad, noise_sigma_per_m}
//     releaser: {tags_per_robot, first_id, per_run_ids}
//
// Every key is optional; absent keys keep their current value.
#pragma once

#include <cstdint>
#include <string>

#include "common/result.h"
#include "config/yaml_fields.h"
#include "sim/sim_options.h"

namespace YAML {
class Node;
}

namespace manifold::config {

// Reads a file whose top level holds the `sim:` mapping; starts from the defaults.
Result<sim::SimOptions> LoadSimConfig(const std::string& yaml_path);

// Applies the contents of a `sim:` mapping over *options; `where` prefixes error locations
// ("maps/office/world.yaml: sim"). On error *options is left unchanged.
Status ApplySimConfig(const YAML::Node& sim_section, const std::string& where,
                      sim::SimOptions* options);

// The file's text for `options` (a `sim:` section), which LoadSimConfig reads back.
std::string WriteSimConfig(const sim::SimOptions& options);

// The key table over `o` (the one place that knows the simulator's keys).
Section SimOptionsSection(sim::SimOptions& o);

}  // namespace manifold::config

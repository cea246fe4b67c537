// Reads a simulator world (ARCHITECTURE.md, Files): a ROS map_server map (`image`,
// `resolution`, `origin`, `negate`, `occupied_thresh`, `free_thresh`, optional `mode`) plus
// `name`, `start_poses: [{tag, x, y, yaw, z}]` (z, the PlayerStart's height, optional), `rfid_tags: [{id, x, y}]`,
// `victims: [{id, name, x, y, status}]` in the REP-103 world frame, and an optional `sim:`
// section (io/sim_config.h). Pixels follow map_server: p = (255 - v) / 255 (v / 255 when
// negate), occupied when p > occupied_thresh, free when p < free_thresh, unknown otherwise;
// the simulator treats unknown as solid. The image's row 0 is the top; `origin` is the world
// pose of the lower-left pixel (its yaw must be 0).
#pragma once

#include <string>

#include "common/result.h"
#include "sim/sim_options.h"
#include "sim/world.h"

namespace manifold::config {

// Loads and validates a world file. A missing file, an unknown or malformed key, an
// out-of-range value, a duplicate tag or id, or a start pose / tag / victim inside a wall or
// outside the map is an error whose `where` names the file and the key, e.g.
// "maps/office/world.yaml: start_poses[2]". When `options` is given, the world's `sim:`
// section is applied over it (and its robot radius is used for the start-pose clearance).
Result<sim::World> LoadWorld(const std::string& yaml_path, sim::SimOptions* options = nullptr);

}  // namespace manifold::config

#include "config/world_config.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <opencv2/core.hpp>
#include <set>

#include "config/sim_config.h"
#include "config/yaml_fields.h"
#include "io/image_file.h"

namespace manifold::config {

namespace {

using geometry::Point2;

// Names go into protocol segments: no spaces, braces or commas.
bool IsToken(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (c == ' ' || c == '\t' || c == '{' || c == '}' || c == ',' || c == '\r' || c == '\n') {
      return false;
    }
  }
  return true;
}

Status CheckKeys(const YAML::Node& node, const std::string& where,
                 const std::set<std::string>& allowed, const std::set<std::string>& required) {
  if (!node.IsMap()) return Error{"expected a mapping", where};
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    if (!allowed.count(key)) return Error{"unknown key '" + key + "'", where + "." + key};
  }
  for (const std::string& key : required) {
    if (!node[key]) return Error{"missing key '" + key + "'", where};
  }
  return OkStatus();
}

struct MapKeys {
  std::string image;
  double resolution = 0.0, origin_x = 0.0, origin_y = 0.0;
  bool negate = false;
  double occupied_thresh = 0.65, free_thresh = 0.196;
};

Result<MapKeys> ReadMapKeys(const YAML::Node& root, const std::string& file) {
  MapKeys k;
  auto image = ReadYamlString(root["image"], file + ": image");
  if (!image) return image.error();
  k.image = *image;
  auto res = ReadYamlDouble(root["resolution"], file + ": resolution");
  if (!res) return res.error();
  if (!(*res > 0.0 && *res <= 10.0)) return Error{"must be in (0, 10] m", file + ": resolution"};
  k.resolution = *res;
  const YAML::Node origin = root["origin"];
  if (!origin.IsSequence() || origin.size() != 3) {
    return Error{"expected [x, y, yaw]", file + ": origin"};
  }
  double o[3];
  for (std::size_t i = 0; i < 3; ++i) {
    auto v = ReadYamlDouble(origin[i], file + ": origin[" + std::to_string(i) + "]");
    if (!v) return v.error();
    o[i] = *v;
  }
  if (o[2] != 0.0)
    return Error{"rotated maps are not supported (yaw must be 0)", file + ": origin"};
  k.origin_x = o[0];
  k.origin_y = o[1];
  if (root["negate"]) {
    auto n = ReadYamlInt(root["negate"], file + ": negate");
    if (!n || (*n != 0 && *n != 1)) return Error{"must be 0 or 1", file + ": negate"};
    k.negate = *n == 1;
  }
  for (auto [key, target] : {std::pair{"occupied_thresh", &k.occupied_thresh},
                             std::pair{"free_thresh", &k.free_thresh}}) {
    auto v = ReadYamlDouble(root[key], file + ": " + key);
    if (!v) return v.error();
    if (*v < 0.0 || *v > 1.0) return Error{"must be in [0, 1]", file + ": " + key};
    *target = *v;
  }
  if (k.free_thresh > k.occupied_thresh) {
    return Error{"free_thresh is above occupied_thresh", file + ": free_thresh"};
  }
  if (root["mode"]) {
    auto m = ReadYamlString(root["mode"], file + ": mode");
    if (!m || (*m != "trinary" && *m != "scale")) {
      return Error{"must be trinary or scale", file + ": mode"};
    }
  }
  return k;
}

Result<sim::OccupancyMap> ReadImage(const MapKeys& k, const std::string& file) {
  std::filesystem::path image_path(k.image);
  if (image_path.is_relative()) image_path = std::filesystem::path(file).parent_path() / image_path;
  // The error_code overload: a name the system refuses (longer than NAME_MAX) threw
  // filesystem_error out of the loader (found by tests/fuzz's config_fuzz).
  std::error_code ec;
  if (!std::filesystem::exists(image_path, ec)) {
    return Error{
        "image file not found: " + image_path.string() + (ec ? " (" + ec.message() + ")" : ""),
        file + ": image"};
  }
  // Through io: the header is checked before OpenCV allocates (a PGM claiming 100000 x 100000).
  cv::Mat img;
  if (Status st = io::ReadGrayImage(image_path.string(), &img); !st) {
    return st.error().In(file + ": image");
  }
  sim::OccupancyMap map(img.cols, img.rows, k.resolution, {k.origin_x, k.origin_y});
  for (int r = 0; r < img.rows; ++r) {
    const std::uint8_t* row = img.ptr<std::uint8_t>(r);
    for (int c = 0; c < img.cols; ++c) {
      const double p = k.negate ? row[c] / 255.0 : (255 - row[c]) / 255.0;
      // Occupied (p > occupied_thresh) and unknown are both solid for the simulator.
      map.SetBlocked(c, img.rows - 1 - r, !(p < k.free_thresh));
    }
  }
  return map;
}

Result<Point2> ReadXY(const YAML::Node& node, const std::string& where) {
  auto x = ReadYamlDouble(node["x"], where + ".x");
  if (!x) return x.error();
  auto y = ReadYamlDouble(node["y"], where + ".y");
  if (!y) return y.error();
  return Point2{*x, *y};
}

Status CheckFree(const sim::OccupancyMap& map, Point2 p, double clearance_m,
                 const std::string& what, const std::string& where) {
  if (!map.Inside(p.x, p.y)) return Error{what + " is outside the map", where};
  if (clearance_m > 0.0 ? map.DiscCollides(p, clearance_m) : map.Occupied(p.x, p.y)) {
    return Error{what + " is inside a wall", where};
  }
  return OkStatus();
}

Status ReadStarts(const YAML::Node& list, const std::string& file, double radius_m,
                  sim::World& world) {
  if (!list.IsSequence()) return Error{"expected a list", file + ": start_poses"};
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = file + ": start_poses[" + std::to_string(i) + "]";
    if (Status s = CheckKeys(list[i], at, {"tag", "x", "y", "yaw", "z"}, {"tag", "x", "y", "yaw"});
        !s) {
      return s;
    }
    auto tag = ReadYamlString(list[i]["tag"], at + ".tag");
    if (!tag || !IsToken(*tag)) return Error{"expected a name without spaces", at + ".tag"};
    if (world.FindStart(*tag)) return Error{"duplicate tag '" + *tag + "'", at + ".tag"};
    auto p = ReadXY(list[i], at);
    if (!p) return p.error();
    auto yaw = ReadYamlDouble(list[i]["yaw"], at + ".yaw");
    if (!yaw) return yaw.error();
    double z = 0.0;  // the PlayerStart's height above the floor, sent in NFO StartPoses
    if (list[i]["z"]) {
      auto height = ReadYamlDouble(list[i]["z"], at + ".z");
      if (!height) return height.error();
      if (*height < -100.0 || *height > 100.0) return Error{"must be in [-100, 100] m", at + ".z"};
      z = *height;
    }
    if (Status s = CheckFree(world.map, *p, radius_m, "start pose", at); !s) return s;
    for (const sim::StartPose& other : world.start_poses) {
      if ((other.pose.translation() - *p).Norm() < 2.0 * radius_m) {
        return Error{"start pose overlaps the robot at " + other.tag, at};
      }
    }
    world.start_poses.push_back({*tag, geometry::SE2(p->x, p->y, *yaw), z});
  }
  return OkStatus();
}

Status ReadTags(const YAML::Node& list, const std::string& file, sim::World& world) {
  if (!list.IsSequence()) return Error{"expected a list", file + ": rfid_tags"};
  std::set<std::int64_t> ids;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = file + ": rfid_tags[" + std::to_string(i) + "]";
    if (Status s = CheckKeys(list[i], at, {"id", "x", "y"}, {"id", "x", "y"}); !s) return s;
    auto id = ReadYamlInt(list[i]["id"], at + ".id");
    if (!id) return id.error();
    if (*id < 0) return Error{"must be >= 0", at + ".id"};
    if (!ids.insert(*id).second) return Error{"duplicate id", at + ".id"};
    auto p = ReadXY(list[i], at);
    if (!p) return p.error();
    if (Status s = CheckFree(world.map, *p, 0.0, "tag", at); !s) return s;
    world.rfid_tags.push_back({*id, *p});
  }
  return OkStatus();
}

Status ReadVictims(const YAML::Node& list, const std::string& file, sim::World& world) {
  if (!list.IsSequence()) return Error{"expected a list", file + ": victims"};
  std::set<std::int64_t> ids;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = file + ": victims[" + std::to_string(i) + "]";
    if (Status s = CheckKeys(list[i], at, {"id", "name", "x", "y", "status"}, {"id", "x", "y"});
        !s) {
      return s;
    }
    sim::Victim v;
    auto id = ReadYamlInt(list[i]["id"], at + ".id");
    if (!id) return id.error();
    if (*id < 0) return Error{"must be >= 0", at + ".id"};
    if (!ids.insert(*id).second) return Error{"duplicate id", at + ".id"};
    v.id = *id;
    v.name = "Victim" + std::to_string(*id);
    for (auto [key, target] : {std::pair{"name", &v.name}, std::pair{"status", &v.status}}) {
      if (!list[i][key]) continue;
      auto s = ReadYamlString(list[i][key], at + "." + key);
      if (!s || !IsToken(*s)) return Error{"expected a word without spaces", at + "." + key};
      *target = *s;
    }
    auto p = ReadXY(list[i], at);
    if (!p) return p.error();
    if (Status s = CheckFree(world.map, *p, 0.0, "victim", at); !s) return s;
    v.position = *p;
    world.victims.push_back(v);
  }
  return OkStatus();
}

Result<sim::World> Load(const YAML::Node& root, const std::string& file, sim::SimOptions* options) {
  const std::set<std::string> keys = {"image",           "resolution",  "origin",  "negate",
                                      "occupied_thresh", "free_thresh", "mode",    "name",
                                      "start_poses",     "rfid_tags",   "victims", "sim"};
  if (!root.IsMap()) return Error{"expected a mapping", file};
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    if (!keys.count(key)) return Error{"unknown key '" + key + "'", file + ": " + key};
  }
  for (const char* key : {"image", "resolution", "origin", "occupied_thresh", "free_thresh"}) {
    if (!root[key]) return Error{std::string("missing key '") + key + "'", file};
  }
  sim::SimOptions scratch = options ? *options : sim::SimOptions{};
  if (root["sim"]) {
    if (Status s = ApplySimConfig(root["sim"], file + ": sim", &scratch); !s) return s.error();
  }
  auto keys_read = ReadMapKeys(root, file);
  if (!keys_read) return keys_read.error();
  auto map = ReadImage(*keys_read, file);
  if (!map) return map.error();
  sim::World world;
  world.map = std::move(*map);
  world.name = std::filesystem::path(file).parent_path().filename().string();
  if (root["name"]) {
    auto name = ReadYamlString(root["name"], file + ": name");
    if (!name || !IsToken(*name)) return Error{"expected a name without spaces", file + ": name"};
    world.name = *name;
  }
  if (root["start_poses"]) {
    if (Status s = ReadStarts(root["start_poses"], file, scratch.robot.radius_m, world); !s) {
      return s.error();
    }
  }
  if (root["rfid_tags"]) {
    if (Status s = ReadTags(root["rfid_tags"], file, world); !s) return s.error();
  }
  if (root["victims"]) {
    if (Status s = ReadVictims(root["victims"], file, world); !s) return s.error();
  }
  if (options) *options = scratch;
  return world;
}

}  // namespace

Result<sim::World> LoadWorld(const std::string& yaml_path, sim::SimOptions* options) {
  auto loaded = LoadYamlFile(yaml_path);
  if (!loaded) return loaded.error();
  const YAML::Node& root = *loaded;
  try {
    return Load(root, yaml_path, options);
  } catch (const YAML::Exception& e) {
    return Error{e.what(), yaml_path};
  }
}

}  // namespace manifold::config

#include "io/geojson.h"

#include <cstdio>

#include "mapping/victim_merge.h"

namespace manifold::io {
namespace {

std::string Num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

// Strings are built by appending (GCC 12 warns falsely on "literal" + std::string chains).
std::string Coord(geometry::Point2 p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%.3f,%.3f]", p.x, p.y);
  return buf;
}

std::string Feature(const std::string& geometry, const std::string& properties) {
  std::string out = "{\"type\":\"Feature\",\"geometry\":";
  out.append(geometry).append(",\"properties\":{").append(properties).append("}}");
  return out;
}

std::string Point(geometry::Point2 p) {
  std::string out = "{\"type\":\"Point\",\"coordinates\":";
  return out.append(Coord(p)).append("}");
}

std::string Collection(const std::vector<std::string>& features) {
  std::string out = "{\"type\":\"FeatureCollection\",\"features\":[";
  for (std::size_t i = 0; i < features.size(); ++i) {
    out.append(i == 0 ? "\n" : ",\n").append(features[i]);
  }
  return out.append("\n]}\n");
}

std::string Prop(const std::string& key, const std::string& json_value) {
  std::string out = JsonString(key);
  return out.append(":").append(json_value);
}

}  // namespace

std::string JsonString(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string FormatPathsGeoJson(const std::vector<mapping::RobotPath>& paths) {
  std::vector<std::string> features;
  for (const auto& p : paths) {
    if (p.poses.empty()) continue;
    std::string line = "{\"type\":\"LineString\",\"coordinates\":[";
    for (std::size_t i = 0; i < p.poses.size(); ++i) {
      line.append(i == 0 ? "" : ",").append(Coord(p.poses[i].world_T_robot.translation()));
    }
    // A LineString needs two positions: a robot that never moved repeats its one pose.
    if (p.poses.size() == 1) {
      line.append(",").append(Coord(p.poses.front().world_T_robot.translation()));
    }
    line.append("]}");
    features.push_back(Feature(line, Prop("robot", JsonString(p.name)) + "," +
                                         Prop("distance_m", Num(mapping::PathLength(p))) + "," +
                                         Prop("start_time_s", Num(p.poses.front().time_s)) + "," +
                                         Prop("end_time_s", Num(p.poses.back().time_s))));
  }
  return Collection(features);
}

std::string FormatVictimsGeoJson(const std::vector<mapping::VictimEstimate>& victims) {
  std::vector<std::string> features;
  for (const auto& v : victims) {
    const auto first = mapping::FirstSighting(v);
    features.push_back(Feature(
        Point(v.world_p), Prop("id", std::to_string(v.id)) + "," +
                              Prop("name", JsonString(v.name)) + "," +
                              Prop("status", JsonString(v.status.empty() ? "unknown" : v.status)) +
                              "," + Prop("method", JsonString(v.method)) + "," +
                              Prop("sightings", std::to_string(v.sightings.size())) + "," +
                              Prop("spread_m", Num(mapping::SightingSpread(v))) + "," +
                              Prop("first_seen_s", first ? Num(first->time_s) : "null") + "," +
                              Prop("robot", first ? JsonString(first->robot) : "null")));
  }
  return Collection(features);
}

std::string FormatTagsGeoJson(const std::vector<mapping::TagEstimate>& tags) {
  std::vector<std::string> features;
  for (const auto& t : tags) {
    const bool dropped = !t.dropped_by.empty();
    features.push_back(Feature(
        Point(t.world_p),
        Prop("id", std::to_string(t.id)) + "," + Prop("sightings", std::to_string(t.sightings)) +
            "," + Prop("source", JsonString(dropped ? "dropped" : "world")) + "," +
            Prop("dropped_by", dropped ? JsonString(t.dropped_by) : "null") + "," +
            Prop("drop_time_s", t.dropped_time_s ? Num(*t.dropped_time_s) : "null")));
  }
  return Collection(features);
}

}  // namespace manifold::io

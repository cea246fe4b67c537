// Strong identifiers shared by every module: robots, nodes of the manifold graph and
// landmarks (RFID tags, victims). Bare integers never cross a module boundary.
#pragma once

#include <compare>
#include <cstdint>
#include <functional>
#include <string>

namespace manifold {

// A robot of the team, numbered in the order the station (or a log) introduces it.
struct RobotId {
  std::uint32_t value = 0;
  auto operator<=>(const RobotId&) const = default;
};

// A node of the manifold: the index-th node made by one robot.
struct NodeId {
  RobotId robot;
  std::uint32_t index = 0;
  auto operator<=>(const NodeId&) const = default;
};

enum class LandmarkType : std::uint8_t { kRfid, kVictim };

// A unique landmark: an RFID tag or a victim, known by the ID the sensor reports.
struct LandmarkId {
  LandmarkType type = LandmarkType::kRfid;
  std::int64_t id = 0;
  auto operator<=>(const LandmarkId&) const = default;
};

std::string ToString(RobotId id);
std::string ToString(NodeId id);       // "r<robot>/<index>"
std::string ToString(LandmarkType t);  // "rfid" or "victim"
std::string ToString(LandmarkId id);

}  // namespace manifold

template <>
struct std::hash<manifold::RobotId> {
  std::size_t operator()(const manifold::RobotId& id) const noexcept {
    return std::hash<std::uint32_t>{}(id.value);
  }
};
template <>
struct std::hash<manifold::NodeId> {
  std::size_t operator()(const manifold::NodeId& id) const noexcept {
    return std::hash<std::uint64_t>{}((std::uint64_t{id.robot.value} << 32) | id.index);
  }
};
template <>
struct std::hash<manifold::LandmarkId> {
  std::size_t operator()(const manifold::LandmarkId& id) const noexcept {
    return std::hash<std::int64_t>{}(id.id) ^ (static_cast<std::size_t>(id.type) << 1);
  }
};

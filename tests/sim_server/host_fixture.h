// Test helpers for SimHost without sockets: a synthetic room, stepping, line counting.
#pragma once

#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "sim/server/host_impl.h"

namespace manifold::sim::server::testing {

// A 10 m x 10 m room with a wall all around, two starts, one tag, one victim.
inline World Room() {
  World world;
  world.name = "room";
  world.map = OccupancyMap(200, 200, 0.05, {0.0, 0.0});
  for (int i = 0; i < 200; ++i) {
    world.map.SetBlocked(i, 0, true);
    world.map.SetBlocked(i, 199, true);
    world.map.SetBlocked(0, i, true);
    world.map.SetBlocked(199, i, true);
  }
  world.start_poses = {{"Start1", geometry::SE2(2.0, 2.0, 0.0)},
                       {"Start2", geometry::SE2(6.0, 6.0, 1.0)}};
  world.rfid_tags = {{7, {3.0, 2.0}}};
  world.victims = {{1, "Victim1", {4.0, 2.0}, "alive"}};
  return world;
}

inline std::vector<std::string> Lines(const std::string& bytes) {
  std::vector<std::string> lines;
  std::istringstream in(bytes);
  for (std::string line; std::getline(in, line);) {
    EXPECT_TRUE(!line.empty() && line.back() == '\r') << line;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

// Steps `seconds` of sim time in 0.01 s steps; returns each client's lines.
inline std::map<ClientId, std::vector<std::string>> StepFor(SimHost& host, double seconds) {
  std::map<ClientId, std::vector<std::string>> out;
  std::vector<ClientOutput> outputs;
  for (int i = 0; i < static_cast<int>(seconds * 100 + 0.5); ++i) host.Step(0.01, &outputs);
  for (auto& o : outputs) {
    for (auto& line : Lines(o.bytes)) out[o.client].push_back(line);
  }
  return out;
}

inline int Count(const std::vector<std::string>& lines, const std::string& marker) {
  int n = 0;
  for (const auto& l : lines) n += l.find(marker) != std::string::npos;
  return n;
}

inline std::string Handle(SimHost& host, ClientId client, const std::string& line) {
  std::string reply;
  host.HandleLine(client, line, &reply);
  return reply;
}

}  // namespace manifold::sim::server::testing

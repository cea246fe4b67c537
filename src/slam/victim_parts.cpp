#include "slam/victim_parts.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <unordered_map>

namespace manifold::slam {
namespace {

using geometry::Point2;

std::size_t Root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

std::uint64_t Key(long x, long y) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) << 32) |
         static_cast<std::uint32_t>(y);
}

// Single linkage: sightings within r of each other share a root. A hash of r-sized buckets
// makes it O(n) for bounded density.
std::vector<std::size_t> Link(const std::vector<Point2>& p, double r) {
  std::vector<std::size_t> parent(p.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> buckets;
  const auto bucket = [&](const Point2& q) {
    return std::pair<long, long>{std::lround(std::floor(q.x / r)),
                                 std::lround(std::floor(q.y / r))};
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto [bx, by] = bucket(p[i]);
    for (long dx = -1; dx <= 1; ++dx) {
      for (long dy = -1; dy <= 1; ++dy) {
        const auto it = buckets.find(Key(bx + dx, by + dy));
        if (it == buckets.end()) continue;
        for (std::size_t j : it->second) {
          if ((p[i] - p[j]).SquaredNorm() < r * r) parent[Root(parent, i)] = Root(parent, j);
        }
      }
    }
    buckets[Key(bx, by)].push_back(i);
  }
  for (std::size_t i = 0; i < p.size(); ++i) parent[i] = Root(parent, i);
  return parent;
}

// The mean over part names of each name's mean position.
Point2 PartBalancedMean(const std::vector<VictimPartSighting>& s, const std::vector<Point2>& p,
                        const std::vector<std::size_t>& members, std::size_t* distinct) {
  std::map<std::string, std::pair<Point2, std::size_t>> by_name;
  for (std::size_t i : members) {
    auto& [sum, n] = by_name[s[i].part_name];
    sum = sum + p[i];
    ++n;
  }
  Point2 mean;
  for (const auto& [name, sum_n] : by_name) {
    mean = mean + sum_n.first * (1.0 / static_cast<double>(sum_n.second));
  }
  *distinct = by_name.size();
  return mean * (1.0 / static_cast<double>(by_name.size()));
}

}  // namespace

std::vector<PartsVictim> ClusterVictimParts(const std::vector<VictimPartSighting>& sightings,
                                            const VictimPartsOptions& options) {
  std::vector<Point2> world_p;
  world_p.reserve(sightings.size());
  for (const auto& s : sightings) world_p.push_back(s.world_T_robot * s.robot_p_part);
  const std::vector<std::size_t> root = Link(world_p, options.link_radius_m);
  std::map<std::size_t, std::vector<std::size_t>> clusters;
  for (std::size_t i = 0; i < sightings.size(); ++i) clusters[root[i]].push_back(i);
  std::vector<PartsVictim> out;
  for (auto& [r, members] : clusters) {
    if (members.size() < options.min_sightings) continue;
    std::stable_sort(members.begin(), members.end(), [&](std::size_t a, std::size_t b) {
      return sightings[a].time_s < sightings[b].time_s;
    });
    PartsVictim v;
    v.world_p = PartBalancedMean(sightings, world_p, members, &v.distinct_parts);
    if (v.distinct_parts < options.min_distinct_parts) continue;
    v.first_seen_s = sightings[members.front()].time_s;
    v.first_robot = sightings[members.front()].robot;
    v.sightings = std::move(members);
    out.push_back(std::move(v));
  }
  std::stable_sort(out.begin(), out.end(), [&](const PartsVictim& a, const PartsVictim& b) {
    return a.first_seen_s < b.first_seen_s ||
           (a.first_seen_s == b.first_seen_s && a.sightings.front() < b.sightings.front());
  });
  for (std::size_t i = 0; i < out.size(); ++i) out[i].number = static_cast<int>(i) + 1;
  return out;
}

}  // namespace manifold::slam

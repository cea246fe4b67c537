#include "mapping/victim_merge.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace manifold::mapping {
namespace {

std::size_t Root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

double Weight(const VictimEstimate& v) {
  return static_cast<double>(std::max<std::size_t>(1, v.sightings.size()));
}

VictimEstimate Join(std::vector<const VictimEstimate*> members) {
  const VictimEstimate* most = *std::max_element(
      members.begin(), members.end(),
      [](const auto* a, const auto* b) { return a->sightings.size() < b->sightings.size(); });
  VictimEstimate out = *most;
  out.sightings.clear();
  geometry::Point2 sum;
  double weight = 0.0;
  for (const VictimEstimate* m : members) {
    out.id = std::min(out.id, m->id);
    sum = sum + m->world_p * Weight(*m);
    weight += Weight(*m);
    out.sightings.insert(out.sightings.end(), m->sightings.begin(), m->sightings.end());
  }
  out.world_p = sum * (1.0 / weight);
  std::stable_sort(out.sightings.begin(), out.sightings.end(),
                   [](const auto& a, const auto& b) { return a.time_s < b.time_s; });
  return out;
}

}  // namespace

std::vector<VictimEstimate> MergeNearbyVictims(std::vector<VictimEstimate> victims,
                                               double radius_m) {
  const std::size_t n = victims.size();
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if ((victims[i].world_p - victims[j].world_p).Norm() < radius_m) {
        parent[Root(parent, i)] = Root(parent, j);
      }
    }
  }
  std::vector<std::vector<const VictimEstimate*>> groups(n);
  for (std::size_t i = 0; i < n; ++i) groups[Root(parent, i)].push_back(&victims[i]);
  std::vector<VictimEstimate> out;
  for (auto& g : groups) {
    if (!g.empty()) out.push_back(Join(std::move(g)));
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  return out;
}

std::optional<VictimSighting> FirstSighting(const VictimEstimate& victim) {
  if (victim.sightings.empty()) return std::nullopt;
  return *std::min_element(victim.sightings.begin(), victim.sightings.end(),
                           [](const auto& a, const auto& b) { return a.time_s < b.time_s; });
}

double SightingSpread(const VictimEstimate& victim) {
  if (victim.sightings.empty()) return 0.0;
  double sum = 0.0;
  for (const VictimSighting& s : victim.sightings) {
    sum += (s.world_p - victim.world_p).SquaredNorm();
  }
  return std::sqrt(sum / static_cast<double>(victim.sightings.size()));
}

}  // namespace manifold::mapping

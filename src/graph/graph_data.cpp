#include "graph/graph_data.h"

#include <tuple>

#include <algorithm>

namespace manifold::graph {

bool ObservedBefore(const LandmarkObservation* a, const LandmarkObservation* b) {
  return std::tie(a->node, a->timestamp_s, a->node_p_landmark.x, a->node_p_landmark.y) <
         std::tie(b->node, b->timestamp_s, b->node_p_landmark.x, b->node_p_landmark.y);
}

const char* ToString(LinkKind kind) {
  switch (kind) {
    case LinkKind::kOdometry:
      return "odometry";
    case LinkKind::kReloc:
      return "reloc";
    case LinkKind::kLoopClosure:
      return "loop-closure";
    case LinkKind::kLandmarkMerge:
      return "landmark-merge";
  }
  return "unknown";
}

const Node* GraphData::FindNode(NodeId id) const {
  const auto it = nodes_.find(id.robot);
  if (it == nodes_.end() || id.index >= it->second.size()) return nullptr;
  return &it->second[id.index];
}

const Node* GraphData::LastNode(RobotId robot) const {
  const auto it = nodes_.find(robot);
  if (it == nodes_.end() || it->second.empty()) return nullptr;
  return &it->second[it->second.size() - 1];
}

const Component* GraphData::FindComponent(ComponentId id) const {
  const auto it = std::lower_bound(components_.begin(), components_.end(), id,
                                   [](const Component& c, ComponentId v) { return c.id < v; });
  return it != components_.end() && it->id == id ? &*it : nullptr;
}

std::vector<const Node*> GraphData::NodesOf(ComponentId component) const {
  std::vector<const Node*> out;
  ForEachNode([&](const Node& n) {
    if (n.component == component) out.push_back(&n);
  });
  return out;
}

std::vector<const Link*> GraphData::LinksOf(ComponentId component) const {
  std::vector<const Link*> out;
  links_.ForEach([&](const Link& l) {
    const Node* from = FindNode(l.from);
    if (from != nullptr && from->component == component) out.push_back(&l);
  });
  return out;
}

std::vector<const LandmarkObservation*> GraphData::ObservationsOf(LandmarkId landmark) const {
  std::vector<const LandmarkObservation*> out;
  observations_.ForEach([&](const LandmarkObservation& o) {
    if (o.landmark == landmark) out.push_back(&o);
  });
  return out;
}

std::vector<const Node*> GraphData::NearestNodes(ComponentId component, geometry::Point2 world_p,
                                                 double max_distance_m,
                                                 std::size_t max_count) const {
  std::vector<std::pair<double, const Node*>> found;
  const double max_d2 = max_distance_m * max_distance_m;
  ForEachNode([&](const Node& n) {
    if (n.component != component) return;
    const double d2 = (n.world_T_node.translation() - world_p).SquaredNorm();
    if (d2 <= max_d2) found.emplace_back(d2, &n);
  });
  const std::size_t count = std::min(max_count, found.size());
  std::partial_sort(found.begin(), found.begin() + count, found.end(),
                    [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<const Node*> out;
  out.reserve(count);
  for (std::size_t k = 0; k < count; ++k) out.push_back(found[k].second);
  return out;
}

}  // namespace manifold::graph

#include "slam/online_refit.h"

#include <map>

namespace manifold::slam {

using geometry::SE2;

namespace {

struct Correction {
  NodeId anchor;       // the robot's newest node in the snapshot
  SE2 world_T_world;   // refitted * before^-1 of that node
};

// Each robot's correction of its newest node in `before` (robots the refit kept unmoved too).
std::map<RobotId, Correction> CorrectionsOf(const graph::GraphData& before,
                                            const graph::GraphData& refitted) {
  std::map<RobotId, Correction> out;
  before.ForEachNode([&](const graph::Node& n) {
    // Nodes come ordered by (robot, index): the last one seen of a robot is its newest.
    const graph::Node* r = refitted.FindNode(n.id);
    if (r == nullptr) return;
    out[n.id.robot] = {n.id, r->world_T_node * n.world_T_node.Inverse()};
  });
  return out;
}

}  // namespace

std::unordered_map<NodeId, SE2> PosesAfterRefit(const graph::GraphData& before,
                                                const graph::GraphData& refitted,
                                                const graph::GraphData& now) {
  std::unordered_map<NodeId, SE2> poses;
  refitted.ForEachNode([&](const graph::Node& n) {
    if (now.FindNode(n.id) != nullptr) poses[n.id] = n.world_T_node;
  });
  const std::map<RobotId, Correction> corrections = CorrectionsOf(before, refitted);
  now.ForEachNode([&](const graph::Node& n) {
    if (before.FindNode(n.id) != nullptr) return;  // refitted above
    const auto it = corrections.find(n.id.robot);
    if (it == corrections.end()) return;  // the robot had no node then: nothing to follow
    const graph::Node* anchor = now.FindNode(it->second.anchor);
    if (anchor == nullptr || anchor->component != n.component) return;  // a fresh track
    poses[n.id] = it->second.world_T_world * n.world_T_node;
  });
  return poses;
}

Result<std::size_t> ApplyRefit(graph::Graph& graph, const graph::GraphData& before,
                               const LoopClosureResult& closed) {
  for (const auto& link : closed.added_links) {
    if (Status st = graph.AddLink(link); !st) return st.error();
  }
  const auto now = graph.Snapshot();  // with the closures: components merged
  if (Status st = graph.SetPoses(PosesAfterRefit(before, *closed.graph, *now)); !st) {
    return st.error();
  }
  return closed.added_links.size();
}

}  // namespace manifold::slam

#include "graph/graph.h"

#include <algorithm>

namespace manifold::graph {
namespace {

bool IsFinite(const geometry::SE2& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.theta());
}

}  // namespace

Result<NodeId> Graph::AddNode(const NewNode& node) {
  std::lock_guard lock(mu_);
  // Refused before a new component is made for it, so a refused node leaves no empty component.
  if (!IsFinite(node.world_T_node)) return Error{"non-finite pose", "Graph::AddNode"};
  ComponentId component;
  if (node.component) {
    if (data_.FindComponent(*node.component) == nullptr) {
      return Error{"unknown component " + std::to_string(node.component->value), "Graph::AddNode"};
    }
    component = *node.component;
  } else {
    component = ComponentId{data_.next_component_++};
    data_.components_.push_back({component, node.robot, 0});  // ids grow, so stays sorted
  }
  return AddNodeLocked(node, component);
}

Result<NodeId> Graph::AddLinkedNode(const NewNode& node, NodeId from,
                                    const geometry::SE2& from_T_node,
                                    const Eigen::Matrix3d& covariance, LinkKind kind) {
  std::lock_guard lock(mu_);
  const Node* from_node = data_.FindNode(from);
  if (from_node == nullptr) {
    return Error{"unknown node " + ToString(from), "Graph::AddLinkedNode"};
  }
  if (!IsFinite(from_T_node) || !covariance.allFinite()) {
    return Error{"non-finite link", "Graph::AddLinkedNode"};
  }
  Result<NodeId> id = AddNodeLocked(node, from_node->component);
  if (!id.ok()) return id;
  data_.links_.PushBack(Link{from, *id, from_T_node, covariance, kind});
  return id;
}

Result<NodeId> Graph::AddNodeLocked(const NewNode& node, ComponentId component) {
  if (!IsFinite(node.world_T_node)) return Error{"non-finite pose", "Graph::AddNode"};
  CowVector<Node>& nodes = data_.nodes_[node.robot];
  const NodeId id{node.robot, static_cast<std::uint32_t>(nodes.size())};
  nodes.PushBack(Node{id, node.timestamp_s, node.world_T_node, node.scan, component});
  ++data_.num_nodes_;
  ++data_.MutableComponent(component)->num_nodes;
  ++data_.version_;
  return id;
}

Status Graph::AddLink(const Link& link) {
  std::lock_guard lock(mu_);
  return AddLinkLocked(link);
}

Status Graph::AddLinkLocked(const Link& link) {
  const Node* from = data_.FindNode(link.from);
  const Node* to = data_.FindNode(link.to);
  if (from == nullptr || to == nullptr) {
    return Error{
        "link " + ToString(link.from) + " -> " + ToString(link.to) + " references an unknown node",
        "Graph::AddLink"};
  }
  if (link.from == link.to) return Error{"link from a node to itself", "Graph::AddLink"};
  if (!IsFinite(link.from_T_to) || !link.covariance.allFinite()) {
    return Error{"non-finite link", "Graph::AddLink"};
  }
  const ComponentId a = from->component, b = to->component;
  data_.links_.PushBack(link);
  if (a != b) MergeLocked(std::min(a, b), std::max(a, b));
  ++data_.version_;
  return OkStatus();
}

void Graph::MergeLocked(ComponentId keep, ComponentId absorb) {
  std::size_t moved = 0;
  for (auto& [robot, nodes] : data_.nodes_) {
    nodes.Update([&](Node& n) {
      if (n.component != absorb) return false;
      n.component = keep;
      ++moved;
      return true;
    });
  }
  auto& comps = data_.components_;
  data_.MutableComponent(keep)->num_nodes += moved;
  comps.erase(std::remove_if(comps.begin(), comps.end(),
                             [&](const Component& c) { return c.id == absorb; }),
              comps.end());
}

Status Graph::AddObservation(const LandmarkObservation& observation) {
  std::lock_guard lock(mu_);
  if (data_.FindNode(observation.node) == nullptr) {
    return Error{"observation from unknown node " + ToString(observation.node),
                 "Graph::AddObservation"};
  }
  data_.observations_.PushBack(observation);
  ++data_.version_;
  return OkStatus();
}

Status Graph::SetPoses(const std::unordered_map<NodeId, geometry::SE2>& world_T_nodes) {
  std::lock_guard lock(mu_);
  for (const auto& [id, pose] : world_T_nodes) {
    if (data_.FindNode(id) == nullptr) {
      return Error{"unknown node " + ToString(id), "Graph::SetPoses"};
    }
    if (!IsFinite(pose)) return Error{"non-finite pose for " + ToString(id), "Graph::SetPoses"};
  }
  for (auto& [robot, nodes] : data_.nodes_) {
    nodes.Update([&](Node& n) {
      const auto it = world_T_nodes.find(n.id);
      if (it == world_T_nodes.end()) return false;
      n.world_T_node = it->second;
      return true;
    });
  }
  ++data_.version_;
  return OkStatus();
}

std::shared_ptr<const GraphData> Graph::Snapshot() const {
  std::lock_guard lock(mu_);
  if (!snapshot_ || snapshot_->version() != data_.version()) {
    snapshot_ = std::make_shared<const GraphData>(data_);
  }
  return snapshot_;
}

}  // namespace manifold::graph

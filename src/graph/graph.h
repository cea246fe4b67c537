// The shared manifold graph (Pfingsthorn, Slamet, Visser 2007): several robot threads add
// nodes, links and landmark observations while readers (renderer, exporter, status) take
// snapshots. Every method takes one short lock; Snapshot() returns an immutable GraphData that
// shares its storage with the live graph (copy-on-write chunks, graph/cow_vector.h), so a
// snapshot costs O(n / 64) pointer copies and a writer never waits for a reader's work.
// Pure data: no threads, no I/O; the mutex only makes concurrent use safe.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <unordered_map>
#include <utility>

#include "common/result.h"
#include "graph/graph_data.h"

namespace manifold::graph {

struct NewNode {
  RobotId robot;
  double timestamp_s = 0.0;
  geometry::SE2 world_T_node;
  std::shared_ptr<const scan::LaserScan> scan;
  // The component to add the node to; none starts a new component (a robot's first node, or a
  // robot that lost track).
  std::optional<ComponentId> component;
};

class Graph {
 public:
  Graph() = default;
  // A graph starting from a copy of `data` (e.g. a snapshot to refit apart from the live one).
  explicit Graph(GraphData data) : data_(std::move(data)) {}

  // Adds a node with the next index of its robot (0, 1, 2, ...). Fails for an unknown component.
  Result<NodeId> AddNode(const NewNode& node);
  // Adds a node in the component of `from` together with the link from -> new node, atomically
  // (no snapshot sees one without the other). node.component is ignored.
  Result<NodeId> AddLinkedNode(const NewNode& node, NodeId from, const geometry::SE2& from_T_node,
                               const Eigen::Matrix3d& covariance,
                               LinkKind kind = LinkKind::kOdometry);
  // Adds a link between existing, distinct nodes. When it joins two components they merge:
  // the lower component id survives and every node of the other is relabelled.
  Status AddLink(const Link& link);
  // Adds an observation made from an existing node.
  Status AddObservation(const LandmarkObservation& observation);
  // Writes back poses (an optimisation result). All ids must exist; otherwise nothing changes.
  Status SetPoses(const std::unordered_map<NodeId, geometry::SE2>& world_T_nodes);

  // The current state, immutable. Repeated calls without changes return the same object.
  std::shared_ptr<const GraphData> Snapshot() const;

 private:
  Result<NodeId> AddNodeLocked(const NewNode& node, ComponentId component);
  Status AddLinkLocked(const Link& link);
  void MergeLocked(ComponentId keep, ComponentId absorb);

  mutable std::mutex mu_;  // guards data_ and snapshot_
  GraphData data_;
  mutable std::shared_ptr<const GraphData> snapshot_;  // cached copy of data_, or null
};

}  // namespace manifold::graph

// The manifold of Pfingsthorn, Slamet, Visser, "A Scalable Hybrid Multi-Robot SLAM Method for
// Highly Detailed Maps" (RoboCup 2007): nodes hold a raw laser scan and a pose estimate, links
// phi = {i, j, delta, Sigma} hold the pose difference i_T_j with its covariance, the graph falls
// into connected components (one per robot at start, a new one when a robot loses track, two
// merged when a link joins them), and landmark observations (RFID tags, victims) tie nodes to
// unique landmarks. GraphData is one immutable, cheaply copied state of it (a snapshot).
#pragma once

#include <Eigen/Core>
#include <compare>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/ids.h"
#include "geometry/se2.h"
#include "graph/cow_vector.h"
#include "scan/laser_scan.h"

namespace manifold::graph {

struct ComponentId {
  std::uint32_t value = 0;
  auto operator<=>(const ComponentId&) const = default;
};

struct Node {
  NodeId id;
  double timestamp_s = 0.0;
  geometry::SE2 world_T_node;                   // current pose estimate
  std::shared_ptr<const scan::LaserScan> scan;  // the raw scan, kept as measured (may be null)
  ComponentId component;                        // the component the node belongs to now
};

enum class LinkKind : std::uint8_t { kOdometry, kReloc, kLoopClosure, kLandmarkMerge };
const char* ToString(LinkKind kind);

struct Link {
  NodeId from;                                               // i
  NodeId to;                                                 // j
  geometry::SE2 from_T_to;                                   // delta = i_T_j
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  // of (x, y, theta), in i's frame
  LinkKind kind = LinkKind::kOdometry;
};

struct LandmarkObservation {
  LandmarkId landmark;
  NodeId node;                                // where it was observed from
  geometry::Point2 node_p_landmark;           // position in the node's frame
  std::optional<Eigen::Matrix2d> covariance;  // of node_p_landmark, when known
  double timestamp_s = 0.0;
  std::string info;  // free payload (victim name, status...)
};

// A canonical order of observations (node, time, position): they arrive in the order the robots'
// threads added them, which differs between a live mission and its replay, so whatever sums
// over them (a landmark's mean, a refit) sorts them first to give the same result.
bool ObservedBefore(const LandmarkObservation* a, const LandmarkObservation* b);

struct Component {
  ComponentId id;
  RobotId robot;  // the robot that started it
  std::size_t num_nodes = 0;
};

class GraphData {
 public:
  std::size_t num_nodes() const { return num_nodes_; }
  // Incremented by every change; equal versions mean equal contents.
  std::uint64_t version() const { return version_; }

  // nullptr when absent. Pointers stay valid as long as this GraphData lives.
  const Node* FindNode(NodeId id) const;
  // The newest node of a robot, if it has any.
  const Node* LastNode(RobotId robot) const;
  const Component* FindComponent(ComponentId id) const;
  const std::vector<Component>& components() const { return components_; }
  const CowVector<Link>& links() const { return links_; }
  const CowVector<LandmarkObservation>& observations() const { return observations_; }

  // All nodes, ordered by (robot, index).
  template <typename Fn>
  void ForEachNode(Fn&& fn) const {
    for (const auto& [robot, nodes] : nodes_) nodes.ForEach(fn);
  }
  std::vector<const Node*> NodesOf(ComponentId component) const;
  std::vector<const Link*> LinksOf(ComponentId component) const;
  // Every observation of one landmark, in the order they were added.
  std::vector<const LandmarkObservation*> ObservationsOf(LandmarkId landmark) const;
  // Up to max_count nodes of `component` within max_distance_m of world_p, nearest first
  // (a linear scan; for re-localisation).
  std::vector<const Node*> NearestNodes(ComponentId component, geometry::Point2 world_p,
                                        double max_distance_m, std::size_t max_count) const;

 private:
  friend class Graph;
  Component* MutableComponent(ComponentId id) {
    return const_cast<Component*>(std::as_const(*this).FindComponent(id));
  }
  std::map<RobotId, CowVector<Node>> nodes_;  // robot -> its nodes, index = NodeId::index
  std::size_t num_nodes_ = 0;
  CowVector<Link> links_;
  CowVector<LandmarkObservation> observations_;
  std::vector<Component> components_;  // live components, by id
  std::uint32_t next_component_ = 0;
  std::uint64_t version_ = 0;
};

}  // namespace manifold::graph

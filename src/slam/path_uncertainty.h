// How uncertain the relative pose of two nodes of the manifold is: the covariance of from_T_node
// composed link by link (geometry/covariance.h) along the least uncertain path of links between
// them (Dijkstra over the links, each link's cost the trace of its covariance with the rotation
// weighted by a lever). Every link's covariance is floored first: the Weighted Scan Matcher's
// own is over-confident along its strong directions. It grows with the drift accumulated since
// the other node (a long way round a loop: metres) and stays small where closures or
// relocalisations tie the two nodes closely; it sizes the windows and gates of relocalisation
// and loop closing (ROBUST-SLAM.md, section 3: "candidate windows that grow with the
// uncertainty accumulated since the candidate node").
#pragma once

#include <Eigen/Core>
#include <optional>
#include <unordered_map>
#include <vector>

#include "common/ids.h"
#include "graph/graph_data.h"

namespace manifold::slam {

struct PathUncertaintyOptions {
  double floor_m = 0.01;    // added to every link's sigma (translation)...
  double floor_rad = 0.003;  // ...and rotation
  double lever_m = 2.0;      // a radian of rotation costs like this many metres (the path cost)
  // No link is taken as more uncertain in translation than ceiling_m + ceiling_per_m times its
  // length (standard deviation; 0 = no ceiling). A degenerate match (a corridor) reports its
  // cap, a metre, along the direction it cannot see, while a robot that moved half a metre
  // did not lose a metre of its position: uncapped, three such links open every window and
  // gate that spans them (relocalisation, loop closing) by metres, onto the next office.
  double ceiling_m = 0.1;
  double ceiling_per_m = 0.2;
};

// The links of a graph prepared for many path queries: who links to whom, and every link's
// bounded covariance and path cost, each computed once, when a query first needs it (loop
// closing asks from every node). Not for concurrent queries.
class PathGraph {
 public:
  PathGraph(const graph::GraphData& data, const PathUncertaintyOptions& options = {});

  // Covariance of from_T_target in `from`'s frame for each target reachable from `from` through
  // links (targets not reachable are absent). Stops once every target is reached.
  std::unordered_map<NodeId, Eigen::Matrix3d> Uncertainty(NodeId from,
                                                          const std::vector<NodeId>& targets) const;

 private:
  struct Step {
    std::size_t link = 0;
    bool forward = true;  // traversed from -> to
  };
  struct Bounded {
    Eigen::Matrix3d covariance;
    double cost = 0.0;  // the path cost of walking the link
  };
  // The link's, computed the first time it is asked for.
  const Bounded& Of(std::size_t link) const;

  const graph::GraphData& data_;
  PathUncertaintyOptions options_;
  std::unordered_map<NodeId, std::vector<Step>> adjacent_;
  mutable std::vector<std::optional<Bounded>> bounded_;  // per link
};

// PathGraph(data, options).Uncertainty(from, targets), for a single query.
std::unordered_map<NodeId, Eigen::Matrix3d> PathUncertainty(
    const graph::GraphData& data, NodeId from, const std::vector<NodeId>& targets,
    const PathUncertaintyOptions& options = {});

}  // namespace manifold::slam

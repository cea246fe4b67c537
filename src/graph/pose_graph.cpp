#include "graph/pose_graph.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cassert>
#include <tuple>

namespace manifold::graph {

Result<std::vector<EdgeEnds>> ResolveEdges(const PoseGraph& graph) {
  std::unordered_map<std::int64_t, std::size_t> index;
  index.reserve(graph.vertices.size());
  for (std::size_t k = 0; k < graph.vertices.size(); ++k) {
    if (!index.emplace(graph.vertices[k].id, k).second) {
      return Error{"duplicate vertex id " + std::to_string(graph.vertices[k].id), "pose graph"};
    }
  }
  std::vector<EdgeEnds> ends;
  ends.reserve(graph.edges.size());
  for (std::size_t e = 0; e < graph.edges.size(); ++e) {
    const auto& edge = graph.edges[e];
    const auto i = index.find(edge.from), j = index.find(edge.to);
    if (i == index.end() || j == index.end()) {
      return Error{"edge " + std::to_string(edge.from) + " -> " + std::to_string(edge.to) +
                       " names an unknown vertex",
                   "pose graph edge " + std::to_string(e)};
    }
    ends.push_back({i->second, j->second});
  }
  return ends;
}

Eigen::Vector3d EdgeResidual(const geometry::SE2& world_T_i, const geometry::SE2& world_T_j,
                             const geometry::SE2& i_T_j_measured) {
  const geometry::SE2 e = i_T_j_measured.Inverse() * (world_T_i.Inverse() * world_T_j);
  return {e.x(), e.y(), e.theta()};
}

Result<double> Chi2(const PoseGraph& graph, const std::vector<geometry::SE2>& poses) {
  if (poses.size() != graph.vertices.size()) return Error{"pose count differs", "Chi2"};
  auto ends = ResolveEdges(graph);
  if (!ends.ok()) return ends.error();
  double chi2 = 0.0;
  for (std::size_t e = 0; e < graph.edges.size(); ++e) {
    const auto& edge = graph.edges[e];
    const Eigen::Vector3d r =
        EdgeResidual(poses[(*ends)[e].from], poses[(*ends)[e].to], edge.delta);
    chi2 += r.dot(edge.information * r);
  }
  return chi2;
}

Result<double> Chi2(const PoseGraph& graph) {
  std::vector<geometry::SE2> poses;
  poses.reserve(graph.vertices.size());
  for (const auto& v : graph.vertices) poses.push_back(v.pose);
  return Chi2(graph, poses);
}

Result<ComponentPoseGraph> ToPoseGraph(const GraphData& data,
                                       std::optional<ComponentId> component) {
  ComponentPoseGraph out;
  std::unordered_map<NodeId, std::int64_t> index;
  data.ForEachNode([&](const Node& n) {
    if (component && n.component != *component) return;
    index.emplace(n.id, static_cast<std::int64_t>(out.node_ids.size()));
    out.graph.vertices.push_back({static_cast<std::int64_t>(out.node_ids.size()), n.world_T_node});
    out.node_ids.push_back(n.id);
  });
  for (std::size_t k = 0; k < data.links().size(); ++k) {
    const Link& link = data.links()[k];
    const auto i = index.find(link.from), j = index.find(link.to);
    if (i == index.end() || j == index.end()) continue;  // another component
    Eigen::LLT<Eigen::Matrix3d> llt(link.covariance);
    if (llt.info() != Eigen::Success) {
      return Error{"covariance not positive definite",
                   "link " + ToString(link.from) + " -> " + ToString(link.to)};
    }
    out.graph.edges.push_back(
        {i->second, j->second, link.from_T_to, llt.solve(Eigen::Matrix3d::Identity())});
  }
  // Links arrive in the order the robots' threads added them, which differs between a live
  // mission and its replay; a canonical edge order makes files and refits identical.
  std::stable_sort(out.graph.edges.begin(), out.graph.edges.end(),
                   [](const PoseGraph::Edge& a, const PoseGraph::Edge& b) {
                     return std::tie(a.from, a.to) < std::tie(b.from, b.to);
                   });
  return out;
}

std::unordered_map<NodeId, geometry::SE2> ToNodePoses(const ComponentPoseGraph& converted,
                                                      const std::vector<geometry::SE2>& poses) {
  assert(poses.size() == converted.node_ids.size());
  std::unordered_map<NodeId, geometry::SE2> out;
  for (std::size_t k = 0; k < poses.size() && k < converted.node_ids.size(); ++k) {
    out.emplace(converted.node_ids[k], poses[k]);
  }
  return out;
}

}  // namespace manifold::graph

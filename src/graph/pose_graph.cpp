#include "graph/pose_graph.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cassert>
#include <map>
#include <tuple>

#include "geometry/covariance.h"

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

Result<std::vector<SightingEnds>> ResolveSightings(const PoseGraph& graph) {
  std::unordered_map<std::int64_t, std::size_t> vertex, landmark;
  for (std::size_t k = 0; k < graph.vertices.size(); ++k) vertex.emplace(graph.vertices[k].id, k);
  for (std::size_t k = 0; k < graph.landmarks.size(); ++k) {
    if (!landmark.emplace(graph.landmarks[k].id, k).second) {
      return Error{"duplicate landmark id " + std::to_string(graph.landmarks[k].id), "pose graph"};
    }
  }
  std::vector<SightingEnds> out;
  out.reserve(graph.sightings.size());
  for (std::size_t s = 0; s < graph.sightings.size(); ++s) {
    const auto v = vertex.find(graph.sightings[s].vertex);
    const auto l = landmark.find(graph.sightings[s].landmark);
    if (v == vertex.end() || l == landmark.end()) {
      return Error{"sighting names an unknown vertex or landmark", "sighting " + std::to_string(s)};
    }
    out.push_back({v->second, l->second});
  }
  return out;
}

Eigen::Vector2d SightingResidual(const geometry::SE2& world_T_vertex, geometry::Point2 world_p,
                                 geometry::Point2 measured) {
  const geometry::Point2 local = world_T_vertex.Inverse() * world_p;
  return {local.x - measured.x, local.y - measured.y};
}

Result<double> Chi2(const PoseGraph& graph, const std::vector<geometry::SE2>& poses,
                    const std::vector<geometry::Point2>* landmark_positions) {
  if (poses.size() != graph.vertices.size()) return Error{"pose count differs", "Chi2"};
  if (landmark_positions && landmark_positions->size() != graph.landmarks.size()) {
    return Error{"landmark count differs", "Chi2"};
  }
  auto ends = ResolveEdges(graph);
  if (!ends.ok()) return ends.error();
  auto seen = ResolveSightings(graph);
  if (!seen.ok()) return seen.error();
  double chi2 = 0.0;
  for (std::size_t e = 0; e < graph.edges.size(); ++e) {
    const auto& edge = graph.edges[e];
    const Eigen::Vector3d r =
        EdgeResidual(poses[(*ends)[e].from], poses[(*ends)[e].to], edge.delta);
    chi2 += r.dot(edge.information * r);
  }
  for (std::size_t s = 0; s < graph.sightings.size(); ++s) {
    const auto& sighting = graph.sightings[s];
    const std::size_t l = (*seen)[s].landmark;
    const geometry::Point2 p =
        landmark_positions ? (*landmark_positions)[l] : graph.landmarks[l].position;
    const Eigen::Vector2d r = SightingResidual(poses[(*seen)[s].vertex], p, sighting.measured);
    chi2 += r.dot(sighting.information * r);
  }
  return chi2;
}

Result<double> Chi2(const PoseGraph& graph) {
  std::vector<geometry::SE2> poses;
  poses.reserve(graph.vertices.size());
  for (const auto& v : graph.vertices) poses.push_back(v.pose);
  return Chi2(graph, poses);
}

namespace {

// The component's landmarks (point vertices at the mean of their sightings) and sightings.
void AddLandmarks(const GraphData& data, const std::unordered_map<NodeId, std::int64_t>& index,
                  const ToPoseGraphOptions& options, ComponentPoseGraph& out) {
  std::map<LandmarkId, std::vector<const LandmarkObservation*>> by_landmark;
  data.observations().ForEach([&](const LandmarkObservation& o) {
    if (index.count(o.node)) by_landmark[o.landmark].push_back(&o);
  });
  const Eigen::Matrix2d isotropic =
      Eigen::Matrix2d::Identity() / (options.sighting_sigma_m * options.sighting_sigma_m);
  for (auto& [id, observations] : by_landmark) {
    std::sort(observations.begin(), observations.end(), ObservedBefore);
    const auto k = static_cast<std::int64_t>(out.landmark_ids.size());
    geometry::Point2 sum;
    for (const LandmarkObservation* o : observations) {
      const Node* node = data.FindNode(o->node);
      sum = sum + node->world_T_node * o->node_p_landmark;
      Eigen::Matrix2d info = isotropic;
      if (o->covariance) {
        Eigen::LLT<Eigen::Matrix2d> llt(*o->covariance);
        if (llt.info() == Eigen::Success) info = llt.solve(Eigen::Matrix2d::Identity());
      }
      out.graph.sightings.push_back({index.at(o->node), k, o->node_p_landmark, info});
    }
    out.graph.landmarks.push_back({k, sum * (1.0 / static_cast<double>(observations.size()))});
    out.landmark_ids.push_back(id);
  }
}

}  // namespace

Result<ComponentPoseGraph> ToPoseGraph(const GraphData& data,
                                       std::optional<ComponentId> component,
                                       const ToPoseGraphOptions& options) {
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
    // The link's covariance is written in i's frame; the edge's residual is in the measured
    // j's frame (EdgeResidual), so its information is that of the covariance rotated there.
    // (Without: a closure or a corridor link whose covariance is long in one direction
    // constrained a direction turned by the link's heading change.)
    Eigen::LLT<Eigen::Matrix3d> llt(geometry::InPoseFrame(link.from_T_to, link.covariance));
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
  AddLandmarks(data, index, options, out);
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

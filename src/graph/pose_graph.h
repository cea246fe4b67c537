// A plain SE(2) pose-graph value (vertices with integer ids and poses, edges with a measured
// relative pose and a 3x3 information matrix), the common ground of the manifold graph, the
// optimiser (optimization/pose_graph_optimizer.h) and g2o files (io/g2o.h). Also the chi^2 of a
// pose graph, as g2o and the pose-graph literature (e.g. Carlone et al., ICRA 2014) report it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "common/result.h"
#include "geometry/se2.h"
#include "graph/graph_data.h"

namespace manifold::graph {

struct PoseGraph {
  struct Vertex {
    std::int64_t id = 0;
    geometry::SE2 pose;  // world_T_vertex
  };
  struct Edge {
    std::int64_t from = 0;                                      // i
    std::int64_t to = 0;                                        // j
    geometry::SE2 delta;                                        // measured i_T_j
    // Of the residual meas^-1 * (x_i^-1 * x_j) over (x, y, theta): in the measured j's frame.
    Eigen::Matrix3d information = Eigen::Matrix3d::Identity();
  };
  // A unique landmark (RFID tag, victim) as a point vertex, and each sighting of it from a
  // pose vertex as a point constraint: measured = R(theta_i)^T (p_landmark - t_i).
  struct Landmark {
    std::int64_t id = 0;
    geometry::Point2 position;  // world frame
  };
  struct Sighting {
    std::int64_t vertex = 0;    // the pose vertex it was seen from
    std::int64_t landmark = 0;  // Landmark::id
    geometry::Point2 measured;  // in the vertex's frame
    Eigen::Matrix2d information = Eigen::Matrix2d::Identity();
  };
  std::vector<Vertex> vertices;
  std::vector<Edge> edges;
  std::vector<Landmark> landmarks;
  std::vector<Sighting> sightings;
};

// Vertex indices (into PoseGraph::vertices) of each edge's ends.
struct EdgeEnds {
  std::size_t from = 0;
  std::size_t to = 0;
};
// Fails on duplicate vertex ids or an edge that names an unknown vertex.
Result<std::vector<EdgeEnds>> ResolveEdges(const PoseGraph& graph);

// Residual of one edge: r = (t, a) with meas^-1 * (x_i^-1 * x_j) = (t, a), the angle a wrapped
// to (-pi, pi] (g2o's EdgeSE2 error; equal to Ceres' pose_graph_2d residual).
Eigen::Vector3d EdgeResidual(const geometry::SE2& world_T_i, const geometry::SE2& world_T_j,
                             const geometry::SE2& i_T_j_measured);

// Pose vertex and landmark indices of each sighting. Fails on duplicate landmark ids or a
// sighting that names an unknown vertex or landmark.
struct SightingEnds {
  std::size_t vertex = 0;
  std::size_t landmark = 0;
};
Result<std::vector<SightingEnds>> ResolveSightings(const PoseGraph& graph);

// Residual of one sighting: R(theta)^T (p - t) - measured.
Eigen::Vector2d SightingResidual(const geometry::SE2& world_T_vertex, geometry::Point2 world_p,
                                 geometry::Point2 measured);

// chi^2 = sum over edges of r^T Omega r (= 2 x the Ceres cost without robust loss), plus the
// same over sightings, for the given poses (one per vertex, same order) and landmark positions
// (one per landmark; none: the landmarks' own). Fails when the ends do not resolve or sizes
// differ.
Result<double> Chi2(const PoseGraph& graph, const std::vector<geometry::SE2>& poses,
                    const std::vector<geometry::Point2>* landmark_positions = nullptr);
// chi^2 at the graph's own vertex poses and landmark positions.
Result<double> Chi2(const PoseGraph& graph);

// A component of a manifold snapshot as a pose graph: vertex k has id k and stands for
// node_ids[k] (ordered by NodeId); information = covariance^-1 of each link. Every landmark seen
// from the component's nodes is a point vertex (landmark k has id k and stands for
// landmark_ids[k], ordered by LandmarkId) at the mean of its sightings, each sighting a point
// constraint with its covariance, or sighting_sigma_m isotropic when it has none.
struct ComponentPoseGraph {
  PoseGraph graph;
  std::vector<NodeId> node_ids;
  std::vector<LandmarkId> landmark_ids;
};
struct ToPoseGraphOptions {
  double sighting_sigma_m = 0.1;
};
// Fails when a link's covariance is not positive definite. Without a component, every node and
// link of the snapshot is converted.
Result<ComponentPoseGraph> ToPoseGraph(const GraphData& data,
                                       std::optional<ComponentId> component = std::nullopt,
                                       const ToPoseGraphOptions& options = {});
// Optimised poses (one per vertex of `converted`) keyed by node, ready for Graph::SetPoses.
std::unordered_map<NodeId, geometry::SE2> ToNodePoses(const ComponentPoseGraph& converted,
                                                      const std::vector<geometry::SE2>& poses);

}  // namespace manifold::graph

// Initial guess for SE(2) pose-graph optimisation by the two linear steps of Carlone, Aragues,
// Castellanos, Bona, "A linear approximation for graph-based simultaneous localization and
// mapping" (RSS 2011, LAGO) and Carlone et al., "Initialization techniques for 3D SLAM"
// (ICRA 2015): (1) orientations, by the chordal relaxation (rotations as unconstrained
// (cos, sin) pairs, linear, then projected back), refined by weighted linear least squares on the
// angles unwrapped at those values; (2) positions, linear given the orientations.
// The nonlinear refinement (pose_graph_optimizer.h) starts from here rather than from the
// odometry chain, which decides the local minimum it ends in.
#pragma once

#include <vector>

#include "common/result.h"
#include "graph/pose_graph.h"

namespace manifold::optimization {

// Poses, one per vertex in graph order. Vertex `fixed_index` keeps its pose; vertices not
// connected to it keep theirs too. Fails on malformed graphs or a singular system.
Result<std::vector<geometry::SE2>> InitializeLinear(const graph::PoseGraph& graph,
                                                    std::size_t fixed_index);

}  // namespace manifold::optimization

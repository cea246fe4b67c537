// g2o text files of SE(2) pose graphs (Kuemmerle, Grisetti, Strasdat, Konolige, Burgard, "g2o:
// A General Framework for Graph Optimization", ICRA 2011): lines
//   VERTEX_SE2 id x y theta
//   EDGE_SE2 i j dx dy dtheta I11 I12 I13 I22 I23 I33   (upper triangle of the information)
// read into and written from graph::PoseGraph. Empty lines, '#' comments and FIX lines are
// skipped on reading; any other line that does not parse is an error naming its line number.
// The manifold graph is exported with vertex ids 0..n-1 in NodeId order.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "common/result.h"
#include "graph/graph_data.h"
#include "graph/pose_graph.h"

namespace manifold::io {

// Parses g2o text; `source` names it in errors ("file.g2o:12: ...").
Result<graph::PoseGraph> ParseG2o(std::string_view text, const std::string& source = "g2o");
Result<graph::PoseGraph> ReadG2o(const std::string& path);

// Vertices then edges, numbers printed so that they read back exactly.
std::string FormatG2o(const graph::PoseGraph& graph);
// Written atomically (io/atomic_file.h).
Status WriteG2o(const std::string& path, const graph::PoseGraph& graph);

// The whole manifold snapshot (every component); node_ids[k] is the node of vertex k.
struct G2oExport {
  std::string text;
  std::vector<NodeId> node_ids;
};
Result<G2oExport> FormatGraphG2o(const graph::GraphData& data);
Status WriteGraphG2o(const std::string& path, const graph::GraphData& data);

}  // namespace manifold::io

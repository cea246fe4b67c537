// Online loop closing on a graph that keeps growing: a closing pass (slam/loop_closure.h) works
// on a snapshot while the robots' SLAM threads go on adding nodes, so when its result is applied
// the live graph holds nodes the refit never saw. Those are moved rigidly with their robot's
// correction of its newest node in the snapshot (world frame: refitted * before^-1), so a chain
// stays consistent with the link it grew from; the snapshot's nodes take their refitted poses.
// A node that is not in the component of its robot's corrected node (a track started afresh
// after the snapshot, at a known start pose) keeps its pose.
// Pure (values in, values out) but for ApplyRefit, which writes to the thread-safe graph; the
// caller keeps every SLAM writer of that graph parked while it runs.
#pragma once

#include <unordered_map>

#include "common/ids.h"
#include "common/result.h"
#include "geometry/se2.h"
#include "graph/graph.h"
#include "graph/graph_data.h"
#include "slam/loop_closure.h"

namespace manifold::slam {

// The poses to write into `now` (the live graph, grown since `before` and holding the closures
// already): every node of `refitted` (the refit of `before`) at its refitted pose, and every node
// of `now` beyond `before` moved by its robot's correction as above.
std::unordered_map<NodeId, geometry::SE2> PosesAfterRefit(const graph::GraphData& before,
                                                          const graph::GraphData& refitted,
                                                          const graph::GraphData& now);

// Applies a closing pass of `before` to `graph`: adds its closures, then writes
// PosesAfterRefit. Returns the number of links added. Nothing but this may write to `graph`
// while it runs (the SLAM threads parked), or a node added meanwhile would not move.
Result<std::size_t> ApplyRefit(graph::Graph& graph, const graph::GraphData& before,
                               const LoopClosureResult& closed);

}  // namespace manifold::slam

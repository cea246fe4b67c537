// The exploration's live map: inserting only new nodes gives the same grid as rendering every
// node at once, and a node that moved makes it render again.
#include "station/live_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "graph/graph.h"
#include "grid/ray_insertion.h"

namespace manifold::station {
namespace {

std::shared_ptr<const scan::LaserScan> Ring(double range) {
  auto s = std::make_shared<scan::LaserScan>();
  s->angle_min_rad = -M_PI / 2;
  s->angle_increment_rad = M_PI / 90;
  s->range_min_m = 0.1;
  s->range_max_m = 10.0;
  s->ranges_m.assign(91, static_cast<float>(range));
  return s;
}

grid::GridOptions Options() {
  grid::GridOptions o;
  o.resolution_m = 0.1;
  return o;
}

// Every node inserted at once into a fresh grid, the reference.
grid::OccupancyGrid AllAtOnce(const graph::GraphData& data) {
  grid::OccupancyGrid g(Options());
  data.ForEachNode([&](const graph::Node& n) {
    EXPECT_TRUE(grid::InsertScan(g, *n.scan, n.world_T_node).ok());
  });
  return g;
}

TEST(LiveMap, IncrementalUpdatesEqualOneFullRender) {
  graph::Graph graph;
  LiveMap map(Options());
  map.Update(*graph.Snapshot());  // an empty graph inserts nothing
  EXPECT_EQ(map.nodes_inserted(), 0u);
  auto first = graph.AddNode({RobotId{0}, 0.0, geometry::SE2(0, 0, 0), Ring(3.0), std::nullopt});
  ASSERT_TRUE(first.ok());
  EXPECT_TRUE(map.Update(*graph.Snapshot()));
  EXPECT_FALSE(map.Update(*graph.Snapshot()));  // nothing new
  for (int i = 1; i < 4; ++i) {
    ASSERT_TRUE(graph
                    .AddLinkedNode({RobotId{0}, 1.0 * i, geometry::SE2(0.5 * i, 0, 0.1 * i),
                                    Ring(3.0 + i), std::nullopt},
                                   NodeId{RobotId{0}, static_cast<std::uint32_t>(i - 1)},
                                   geometry::SE2(0.5, 0, 0.1), Eigen::Matrix3d::Identity())
                    .ok());
    EXPECT_TRUE(map.Update(*graph.Snapshot()));
  }
  EXPECT_EQ(map.nodes_inserted(), 4u);
  EXPECT_EQ(map.full_renders(), 0u);
  const grid::OccupancyGrid reference = AllAtOnce(*graph.Snapshot());
  ASSERT_GT(reference.width(), 0);
  int compared = 0;
  for (double y = -6; y <= 6; y += 0.1) {
    for (double x = -6; x <= 8; x += 0.1) {
      EXPECT_EQ(map.grid().StateAt({x, y}), reference.StateAt({x, y})) << x << "," << y;
      ++compared;
    }
  }
  EXPECT_GT(compared, 10000);
}

TEST(LiveMap, AMovedNodeRendersEverythingAgainAtTheNewPoses) {
  graph::Graph graph;
  auto id = graph.AddNode({RobotId{0}, 0.0, geometry::SE2(0, 0, 0), Ring(2.0), std::nullopt});
  ASSERT_TRUE(id.ok());
  LiveMap map(Options());
  map.Update(*graph.Snapshot());
  EXPECT_EQ(map.grid().StateAt({2.05, 0.0}), grid::CellState::kOccupied);
  ASSERT_TRUE(graph.SetPoses({{*id, geometry::SE2(5.0, 0, 0)}}).ok());
  EXPECT_TRUE(map.Update(*graph.Snapshot()));
  EXPECT_EQ(map.full_renders(), 1u);
  EXPECT_EQ(map.grid().StateAt({7.05, 0.0}), grid::CellState::kOccupied);
  EXPECT_NE(map.grid().StateAt({2.05, 0.0}), grid::CellState::kOccupied);
}

// A node a million metres from the others (issue 13) is left out of the map and counted: the
// grid does not try to grow to 2e7 x 2e7 cells.
TEST(LiveMap, ANodeFarBeyondTheGridsCapIsLeftOutAndCounted) {
  graph::Graph graph;
  LiveMap map(Options());
  ASSERT_TRUE(
      graph.AddNode({RobotId{0}, 0.0, geometry::SE2(0, 0, 0), Ring(3.0), std::nullopt}).ok());
  ASSERT_TRUE(
      graph.AddNode({RobotId{1}, 0.0, geometry::SE2(1e6, 0, 0), Ring(3.0), std::nullopt}).ok());
  map.Update(*graph.Snapshot());
  EXPECT_EQ(map.scans_refused(), 1u);
  EXPECT_NE(map.last_error().find("max_cells"), std::string::npos) << map.last_error();
  EXPECT_LE(static_cast<std::size_t>(map.grid().width()) * map.grid().height(),
            Options().max_cells);
  EXPECT_EQ(map.grid().StateAt({2.0, 0.0}), grid::CellState::kFree);
}

}  // namespace
}  // namespace manifold::station

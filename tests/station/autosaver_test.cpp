#include "station/autosaver.h"

#include <gtest/gtest.h>

#include <memory>

#include "graph/graph.h"
#include "support/files.h"
#include "support/synthetic_world.h"

namespace manifold::station {
namespace {

namespace fs = std::filesystem;
using geometry::SE2;

// Two nodes of one robot in the room with boxes, linked, each pose recorded.
OutputJob TwoNodeJob(graph::Graph& graph) {
  manifold::testing::LaserSpec spec;
  spec.range_sigma_m = 0.0;
  auto scan_at = [&](const SE2& p) {
    return std::make_shared<scan::LaserScan>(
        manifold::testing::Cast(manifold::testing::RoomWithBoxes(), p, spec, 1));
  };
  const SE2 a(0.0, 0.0, 0.0), b(0.5, 0.0, 0.1);
  auto n0 = graph.AddNode({RobotId{0}, 1.0, a, scan_at(a), std::nullopt});
  EXPECT_TRUE(n0.ok());
  auto n1 = graph.AddLinkedNode({RobotId{0}, 2.0, b, scan_at(b), std::nullopt}, *n0,
                                a.Inverse() * b, Eigen::Matrix3d::Identity() * 1e-4);
  EXPECT_TRUE(n1.ok());
  OutputJob job;
  job.graph = graph.Snapshot();
  std::vector<slam::TrajectoryEntry> poses = {{1.0, *n0, {}}, {2.0, *n1, {}}};
  job.tracks.push_back(AnchoredTrajectory{"Robot1", RobotId{0}, poses});
  job.summary = "stop_reason: \"test\"\n";
  return job;
}

TEST(Autosaver, WritesEveryOutputInTheBackgroundWithTheLoopClosingLines) {
  const fs::path dir = manifold::testing::FreshTestDir("autosaver");
  graph::Graph graph;
  Autosaver saver(dir.string(), config::DefaultSlamConfig());
  ASSERT_TRUE(saver.Start(TwoNodeJob(graph)));
  saver.Join();
  EXPECT_FALSE(saver.busy());
  EXPECT_EQ(saver.started(), 1u);
  for (const char* f :
       {"map.pgm", "map.yaml", "map.png", "graph.g2o", "landmarks.csv", "trajectories/Robot1.tum",
        "summary.yaml", "report/map.tif", "report/jury.tif", "report/annotated.png",
        "report/victims.txt", "report/paths.geojson", "report/report.yaml"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  const std::string summary = manifold::testing::ReadText(dir / "summary.yaml");
  EXPECT_EQ(summary.rfind("stop_reason: \"test\"\n", 0), 0u) << summary;
  EXPECT_NE(summary.find("components_after_loop_closing: 1\n"), std::string::npos) << summary;
  const std::string tum = manifold::testing::ReadText(dir / "trajectories/Robot1.tum");
  EXPECT_EQ(std::count(tum.begin(), tum.end(), '\n'), 2);
}

TEST(Autosaver, AJobWithoutNodesWritesNothing) {
  const fs::path dir = manifold::testing::FreshTestDir("autosaver");
  graph::Graph graph;
  Autosaver saver(dir.string(), config::DefaultSlamConfig());
  OutputJob empty;
  empty.graph = graph.Snapshot();
  ASSERT_TRUE(saver.Start(std::move(empty)));
  saver.Join();
  EXPECT_FALSE(fs::exists(dir / "summary.yaml"));
  EXPECT_FALSE(fs::exists(dir / "report"));
}

}  // namespace
}  // namespace manifold::station

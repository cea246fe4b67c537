#include "io/mission_folder.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "io/atomic_file.h"
#include "io/map_server.h"
#include "io/tum.h"
#include "support/files.h"

namespace manifold::io {
namespace {

namespace fs = std::filesystem;

fs::path Folder() {
  const fs::path d = manifold::testing::FreshTestDir("folder");
  const grid::GridOptions o;
  grid::OccupancyGrid g(o, {-1.0, -2.0}, 40, 20);
  g.SetLogOdds({3, 4}, o.clamp_min);
  EXPECT_TRUE(WriteMapServer(g, (d / "map").string()));
  EXPECT_TRUE(WriteTum((d / "trajectories/RobotB.tum").string(),
                       {{5.0, geometry::SE2(0, 0, 0)}, {7.5, geometry::SE2(1, 0, 0)}}));
  EXPECT_TRUE(WriteTum((d / "trajectories/RobotA.tum").string(), {{4.0, geometry::SE2(0, 1, 0)}}));
  EXPECT_TRUE(WriteFileAtomically((d / "landmarks.csv").string(),
                                  "type,id,x,y\nrfid,3,1.5,2.5\nvictim,9,0.5,-1.0\n"));
  return d;
}

TEST(MissionFolder, ReadsTheMapThePathsAndTheLandmarks) {
  const auto f = ReadMissionFolder(Folder().string());
  ASSERT_TRUE(f.ok()) << f.error().Message();
  EXPECT_EQ(f->grid.width(), 40);
  EXPECT_NEAR(f->grid.origin().x, -1.0, 1e-9);
  EXPECT_EQ(f->grid.State({3, 4}), grid::CellState::kFree);
  ASSERT_EQ(f->report.paths.size(), 2u);
  EXPECT_EQ(f->report.paths[0].name, "RobotA");  // sorted by file name
  EXPECT_EQ(f->report.paths[1].poses.size(), 2u);
  EXPECT_EQ(f->victim_sensor_poses.size(), 3u);
  EXPECT_NEAR(f->report.info.mission_time_s, 3.5, 1e-9);
  ASSERT_EQ(f->report.tags.size(), 1u);
  EXPECT_EQ(f->report.tags[0].id, 3);
  ASSERT_EQ(f->report.victims.size(), 1u);
  EXPECT_EQ(f->report.victims[0].id, 9);
  EXPECT_EQ(f->report.victims[0].method, "VictRFID");
  EXPECT_NEAR(f->report.victims[0].world_p.y, -1.0, 1e-12);
}

TEST(MissionFolder, AFolderWithoutAMapIsAnError) {
  const fs::path d = Folder();
  fs::remove(d / "map.yaml");
  EXPECT_FALSE(ReadMissionFolder(d.string()).ok());
}

}  // namespace
}  // namespace manifold::io

#include "config/world_config.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "io/atomic_file.h"
#include "sim/simulation.h"
#include "support/files.h"

namespace manifold::config {
namespace {

namespace fs = std::filesystem;

fs::path TempDir() { return manifold::testing::FreshTestDir("world_config"); }

// A 40 x 30 pixel map (2 x 1.5 m at 0.05 m) with a 3-pixel black border, a black pixel in the
// image's top-left interior corner and a grey (unknown) block.
void WriteImage(const fs::path& path) {
  cv::Mat img(30, 40, CV_8UC1, cv::Scalar(254));
  img.rowRange(0, 3).setTo(0);
  img.rowRange(27, 30).setTo(0);
  img.colRange(0, 3).setTo(0);
  img.colRange(37, 40).setTo(0);
  img.at<std::uint8_t>(3, 3) = 0;
  img(cv::Rect(30, 20, 4, 4)).setTo(205);
  cv::imwrite(path.string(), img);
}

const char* kGoodYaml = R"(name: Tiny
image: tiny.pgm
resolution: 0.05
origin: [-1.0, 2.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
start_poses:
  - {tag: Start1, x: 0.0, y: 2.75, yaw: 0.5}
rfid_tags:
  - {id: 3, x: -0.5, y: 2.5}
victims:
  - {id: 1, name: Victim1, x: 0.5, y: 3.0, status: alive}
)";

std::string Write(const std::string& name, const std::string& yaml) {
  const fs::path dir = TempDir();
  WriteImage(dir / "tiny.pgm");
  const fs::path path = dir / name;
  std::ofstream(path) << yaml;
  return path.string();
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

TEST(WorldFileTest, EveryShippedWorldLoadsAndSeatsEightRobots) {
  int worlds = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(MANIFOLD_SOURCE_DIR) / "maps")) {
    const fs::path yaml = entry.path() / "world.yaml";
    if (!fs::exists(yaml)) continue;
    ++worlds;
    sim::SimOptions options;
    auto world = LoadWorld(yaml.string(), &options);
    ASSERT_TRUE(world.ok()) << world.error().Message();
    EXPECT_NEAR(world->resolution_m(), 0.05, 1e-12);
    EXPECT_GE(world->start_poses.size(), 8u) << yaml;
    EXPECT_GE(world->rfid_tags.size(), 15u) << yaml;
    EXPECT_GE(world->victims.size(), 8u) << yaml;
    sim::Simulation sim(std::move(*world), options, 1);
    for (int i = 1; i <= 8; ++i) {
      const std::string n = std::to_string(i);
      const std::string tag = "Start" + n;
      EXPECT_TRUE(sim.SpawnAtStart("R" + n, tag).ok()) << yaml << " " << tag;
    }
  }
  EXPECT_GE(worlds, 3);
}

TEST(WorldFileTest, PixelsFollowMapServer) {
  auto w = LoadWorld(Write("good.yaml", kGoodYaml));
  ASSERT_TRUE(w.ok()) << w.error().Message();
  EXPECT_EQ(w->name, "Tiny");
  EXPECT_EQ(w->map.width(), 40);
  EXPECT_EQ(w->map.height(), 30);
  // Image pixel (row 3, col 3) is at world x = -1 + 3.5 * 0.05, y = 2 + (30 - 3 - 0.5) * 0.05.
  EXPECT_TRUE(w->Occupied(-1.0 + 3.5 * 0.05, 2.0 + 26.5 * 0.05));
  EXPECT_FALSE(w->Occupied(-1.0 + 3.5 * 0.05, 2.0 + 3.5 * 0.05));
  EXPECT_TRUE(w->Occupied(-1.0 + 31.5 * 0.05, 2.0 + 7.5 * 0.05));  // unknown is solid
  EXPECT_TRUE(w->Occupied(-1.0 + 0.5 * 0.05, 2.5));                // border
  ASSERT_EQ(w->start_poses.size(), 1u);
  EXPECT_NEAR(w->start_poses[0].pose.theta(), 0.5, 1e-12);
  EXPECT_NEAR(w->start_poses[0].z_m, 0.0, 1e-12);  // no height given
  auto high = LoadWorld(Write("high.yaml", Replace(kGoodYaml, "yaw: 0.5}", "yaw: 0.5, z: 0.4}")));
  ASSERT_TRUE(high.ok()) << high.error().Message();
  EXPECT_NEAR(high->start_poses[0].z_m, 0.4, 1e-12);  // the PlayerStart's height
  EXPECT_EQ(w->rfid_tags.at(0).id, 3);
  EXPECT_EQ(w->victims.at(0).status, "alive");
  auto negated = LoadWorld(Write("neg.yaml", Replace(kGoodYaml, "negate: 0", "negate: 1")));
  ASSERT_FALSE(negated.ok());  // everything white is now a wall, so Start1 is inside one
  EXPECT_NE(negated.error().where.find("start_poses[0]"), std::string::npos);
}

TEST(WorldFileTest, MissingFilesAreErrorsNamingThem) {
  auto w = LoadWorld("/nonexistent/world.yaml");
  ASSERT_FALSE(w.ok());
  EXPECT_EQ(w.error().where, "/nonexistent/world.yaml");
  const std::string path = Write("noimage.yaml", Replace(kGoodYaml, "tiny.pgm", "none.pgm"));
  auto no_image = LoadWorld(path);
  ASSERT_FALSE(no_image.ok());
  EXPECT_EQ(no_image.error().where, path + ": image");
  // A name longer than a file name may be: an error, not an exception.
  const std::string long_name =
      Write("longimage.yaml", Replace(kGoodYaml, "tiny.pgm", std::string(300, 'x') + ".pgm"));
  auto too_long = LoadWorld(long_name);
  ASSERT_FALSE(too_long.ok());
  EXPECT_EQ(too_long.error().where, long_name + ": image");
}

// Issue 13: a directory, /dev/zero or an oversized file as the world is a clear error, read
// through io::ReadFile's bound rather than by yaml-cpp without one.
TEST(WorldFileTest, ADirectoryAnEndlessDeviceOrAHugeFileAsTheWorldAreClearErrors) {
  auto dir = LoadWorld(TempDir().string());
  ASSERT_FALSE(dir.ok());
  EXPECT_NE(dir.error().what.find("is a directory"), std::string::npos) << dir.error().Message();
  auto zero = LoadWorld("/dev/zero");
  ASSERT_FALSE(zero.ok());
  EXPECT_EQ(zero.error().where, "/dev/zero");
  const fs::path huge = TempDir() / "huge_world.yaml";
  {
    std::ofstream f(huge, std::ios::binary);
    const std::string comment = "# " + std::string(1 << 20, 'x') + "\n";
    for (std::size_t i = 0; i <= (io::kMaxYamlFileBytes >> 20); ++i) f << comment;
  }
  auto big = LoadWorld(huge.string());
  ASSERT_FALSE(big.ok());
  EXPECT_NE(big.error().what.find("larger than"), std::string::npos) << big.error().Message();
}

TEST(WorldFileTest, AnImageWhoseHeaderClaimsTooManyPixelsIsAnErrorBeforeDecoding) {
  const std::string path = Write("huge.yaml", kGoodYaml);
  std::ofstream(fs::path(path).parent_path() / "tiny.pgm", std::ios::binary)
      << "P5\n# a lie\n100000 100000\n255\n";
  auto w = LoadWorld(path);
  ASSERT_FALSE(w.ok());
  EXPECT_EQ(w.error().where.rfind(path + ": image", 0), 0u) << w.error().Message();
  EXPECT_NE(w.error().what.find("100000 x 100000 pixels"), std::string::npos)
      << w.error().Message();
}

TEST(WorldFileTest, BadKeysAndValuesAreErrorsNamingTheKey) {
  struct Case {
    std::string from, to, where;
  };
  const std::vector<Case> cases = {
      {"negate: 0", "negate: 0\ncolour: red", "colour"},
      {"negate: 0", "negate: 2", "negate"},
      {"resolution: 0.05", "resolution: -0.05", "resolution"},
      {"resolution: 0.05", "resolution: fine", "resolution"},
      {"free_thresh: 0.196", "free_thresh: 1.5", "free_thresh"},
      {"origin: [-1.0, 2.0, 0.0]", "origin: [-1.0, 2.0]", "origin"},
      {"yaw: 0.5}", "yaw: 0.5, speed: 2}", "start_poses[0].speed"},
      {"yaw: 0.5}", "yaw: north}", "start_poses[0].yaw"},
      {"{id: 3,", "{id: -3,", "rfid_tags[0].id"},
      {"status: alive", "status: very alive", "victims[0].status"},
      {"name: Victim1", "name: Victim1, age: 40", "victims[0].age"},
      {"start_poses:\n", "start_poses:\n  - {tag: Start1, x: -0.4, y: 3.0, yaw: 0}\n",
       "start_poses[1].tag"},  // duplicate tag
      {"start_poses:\n", "start_poses:\n  - {tag: Start2, x: -0.4, y: 3.0, yaw: 0}\n",
       "start_poses[1]"},  // overlapping Start1
  };
  for (const Case& c : cases) {
    const std::string path = Write("bad.yaml", Replace(kGoodYaml, c.from, c.to));
    auto w = LoadWorld(path);
    ASSERT_FALSE(w.ok()) << c.to;
    EXPECT_EQ(w.error().where, path + ": " + c.where) << c.to << " -> " << w.error().Message();
  }
}

TEST(WorldFileTest, StartPoseInAWallOrOutsideIsAnError) {
  for (const char* to : {"x: -0.95, y: 2.75", "x: -0.85, y: 2.75", "x: 5.0, y: 2.75"}) {
    const std::string path = Write("wall.yaml", Replace(kGoodYaml, "x: 0.0, y: 2.75", to));
    auto w = LoadWorld(path);
    ASSERT_FALSE(w.ok()) << to;
    EXPECT_EQ(w.error().where, path + ": start_poses[0]") << w.error().Message();
  }
  const std::string tag =
      Write("tagwall.yaml", Replace(kGoodYaml, "x: -0.5, y: 2.5", "x: -0.98, y: 2.5"));
  auto w = LoadWorld(tag);
  ASSERT_FALSE(w.ok());
  EXPECT_EQ(w.error().where, tag + ": rfid_tags[0]");
}

TEST(WorldFileTest, SimSectionOverridesOptions) {
  const std::string yaml = std::string(kGoodYaml) + "sim:\n  victim_parts: {enabled: true}\n";
  sim::SimOptions o;
  auto w = LoadWorld(Write("simsec.yaml", yaml), &o);
  ASSERT_TRUE(w.ok()) << w.error().Message();
  EXPECT_TRUE(o.victim_parts.enabled);
  const std::string bad =
      Write("simbad.yaml", std::string(kGoodYaml) + "sim: {laser: {fovv: 1}}\n");
  auto b = LoadWorld(bad, &o);
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.error().where, bad + ": sim.laser.fovv");
}

}  // namespace
}  // namespace manifold::config

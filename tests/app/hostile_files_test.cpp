// Issue 13's offline hostile inputs, run as a user would: every one gives a clear message and
// exit code 2 (bad input), quickly, with no abort and no unbounded growth. /dev/zero as a log or a
// map, a directory, a 20 MB line, a world whose PGM header claims 100000 x 100000 pixels, and an
// output folder that cannot be written (checked before the work).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/command.h"
#include "support/files.h"

namespace {

namespace fs = std::filesystem;

using manifold::testing::CommandRun;

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAsan = true;  // ASan reserves terabytes of address space: no ulimit -v then
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAsan = true;
#else
constexpr bool kAsan = false;
#endif
#else
constexpr bool kAsan = false;
#endif

// Runs the binary under a 2 GB address-space limit (the station's RSS target; not under ASan): an
// input that made it allocate without bound fails the run instead of the machine.
CommandRun RunManifold(const std::string& args) {
  return manifold::testing::RunCommand(std::string(kAsan ? "" : "ulimit -v 2097152; ") +
                                       MANIFOLD_BINARY + " " + args);
}

bool Says(const CommandRun& r, const std::string& what) {
  return r.out.find(what) != std::string::npos;
}

const std::string kWorld = std::string(MANIFOLD_SOURCE_DIR) + "/maps/testroom/world.yaml";

TEST(HostileFiles, ReplayOfDevZeroADirectoryOrA20MbLineSaysWhatItIs) {
  const fs::path dir = manifold::testing::FreshTestDir("hostile_replay");
  CommandRun r = RunManifold("replay /dev/zero --out " + (dir / "a").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_TRUE(Says(r, "line 1 too long")) << r.out;
  r = RunManifold("replay " + dir.string() + " --out " + (dir / "b").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_TRUE(Says(r, "is a directory")) << r.out;
  {
    std::ofstream f(dir / "long.log", std::ios::binary);
    f << "# manifold-session 1\n0.1 Robot1 > INIT {ClassName USARBot.P2AT} {Name Robot1}\n0.2 "
         "Robot1 < SEN {Time 1.0} {Type RangeScanner} {Range "
      << std::string(20u << 20, '1') << "}\n";
  }
  r = RunManifold("replay " + (dir / "long.log").string() + " --out " + (dir / "c").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_TRUE(Says(r, "line 3 too long")) << r.out;
}

TEST(HostileFiles, ReplayChecksItsOutputFolderBeforeTheWork) {
  const fs::path dir = manifold::testing::FreshTestDir("hostile_out");
  manifold::testing::WriteText(dir / "file", "not a folder");
  // A log that replays fine elsewhere: the CARMEN sample of the io tests.
  manifold::testing::WriteText(
      dir / "tiny.clf",
      "FLASER 3 1.0 1.0 1.0 0 0 0 0 0 0 1.0 host 1.0\nFLASER 3 1.0 1.0 1.0 0 0 0 0 0 0 1.2 "
      "host 1.2\n");
  const CommandRun r =
      RunManifold("replay " + (dir / "tiny.clf").string() + " --out " + (dir / "file" / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_TRUE(Says(r, "cannot create the output folder")) << r.out;
  EXPECT_FALSE(Says(r, "replayed")) << r.out;
}

TEST(HostileFiles, EvalMapAndSimRefuseEndlessFilesAndImagesClaimingTooManyPixels) {
  const fs::path dir = manifold::testing::FreshTestDir("hostile_images");
  CommandRun r = RunManifold("eval map --map /dev/zero --world " + kWorld);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_TRUE(Says(r, "larger than")) << r.out;
  // The testroom world with its map replaced by a PGM header claiming 100000 x 100000.
  std::string yaml = manifold::testing::ReadText(kWorld);
  ASSERT_FALSE(yaml.empty());
  manifold::testing::WriteText(dir / "world.yaml", yaml);
  manifold::testing::WriteText(dir / "map.pgm", "P5\n100000 100000\n255\n\x01\x02\x03");
  const std::string world = (dir / "world.yaml").string();
  r = RunManifold("eval map --map " + world + " --world " + kWorld);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_TRUE(Says(r, "100000 x 100000 pixels")) << r.out;
  r = RunManifold("sim --world " + world + " --port 0 --duration 1");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_TRUE(Says(r, "100000 x 100000 pixels")) << r.out;
  r = RunManifold("eval map --map " + dir.string() + " --world " + kWorld);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_TRUE(Says(r, "is a directory")) << r.out;
}

}  // namespace

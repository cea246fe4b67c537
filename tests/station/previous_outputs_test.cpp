// Clearing a previous run's outputs: the files manifold writes go, everything else stays.
#include "station/previous_outputs.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "station/report_export.h"
#include "support/files.h"

namespace manifold::station {
namespace {

namespace fs = std::filesystem;

void Put(const fs::path& p) {
  fs::create_directories(p.parent_path());
  testing::WriteText(p, "x\n");
}

TEST(ClearPreviousOutputs, RemovesManifoldsFilesAndKeepsEverythingElse) {
  const fs::path dir = testing::FreshTestDir("previous_outputs");
  std::vector<fs::path> ours = {dir / "trajectories/Robot1.tum", dir / "trajectories/a_b.tum"};
  for (const std::string& f : OutputFiles()) ours.push_back(dir / f);
  for (const std::string& f : ReportBundleFiles()) ours.push_back(dir / "report" / f);
  for (const fs::path& p : ours) Put(p);
  const char* theirs[] = {
      "session.log",       "notes.txt",        "map.png.bak",     "trajectories/notes.txt",
      "report/judges.txt", "other/Robot1.tum", "truth/Robot1.tum"};
  for (const char* f : theirs) Put(dir / f);
  fs::create_directories(dir / "trajectories" / "kept.tum");  // a folder, not a file

  const auto removed = ClearPreviousOutputs(dir.string());
  ASSERT_TRUE(removed.ok()) << removed.error().Message();
  EXPECT_EQ(*removed, ours.size());
  for (const char* f : theirs) EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_TRUE(fs::is_directory(dir / "trajectories" / "kept.tum"));
  for (const fs::path& p : ours) EXPECT_FALSE(fs::exists(p)) << p;
}

TEST(ClearPreviousOutputs, RemovesTheFoldersItEmptiedAndToleratesAMissingFolder) {
  const fs::path dir = testing::FreshTestDir("previous_outputs");
  Put(dir / "trajectories" / "Robot9.tum");
  Put(dir / "report" / "map.tif");
  const auto removed = ClearPreviousOutputs(dir.string());
  ASSERT_TRUE(removed.ok());
  EXPECT_EQ(*removed, 2u);
  EXPECT_FALSE(fs::exists(dir / "trajectories"));
  EXPECT_FALSE(fs::exists(dir / "report"));
  EXPECT_TRUE(fs::is_directory(dir));
  const auto none = ClearPreviousOutputs((dir / "missing").string());
  ASSERT_TRUE(none.ok());
  EXPECT_EQ(*none, 0u);
  EXPECT_EQ(ClearedOutputsLine("out", 0), "");
  EXPECT_NE(ClearedOutputsLine("out", 3).find("3 files removed"), std::string::npos);
}

}  // namespace
}  // namespace manifold::station

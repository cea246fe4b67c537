// The simulator's truth files: every robot whose name the station could use gets its files, and
// a name it could not (too long, or the same file as another's) gives a clear error instead of
// losing landmarks.csv or sharing a file.
#include "sim/truth_files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/files.h"

namespace manifold::sim {
namespace {

namespace fs = std::filesystem;

Truth TwoRobotsAndATag(const std::string& first, const std::string& second) {
  Truth truth;
  truth.trajectories[first] = {{1.0, geometry::SE2(1.0, 2.0, 0.0)}};
  truth.trajectories[second] = {{1.0, geometry::SE2(3.0, 4.0, 0.0)}};
  TagInfo tag;
  tag.id = 10000;
  tag.position = {5.0, 6.0};
  truth.tags.push_back(tag);
  return truth;
}

TEST(WriteTruthFiles, WritesEveryRobotAndTheLandmarks) {
  const fs::path dir = testing::FreshTestDir("truth_ok");
  ASSERT_TRUE(WriteTruthFiles(dir.string(), TwoRobotsAndATag("Robot1", "Robot2")).ok());
  EXPECT_TRUE(fs::exists(dir / "Robot1.tum"));
  EXPECT_TRUE(fs::exists(dir / "Robot2.tum"));
  EXPECT_NE(testing::ReadText(dir / "landmarks.csv").find("rfid,10000"), std::string::npos);
}

TEST(WriteTruthFiles, ATooLongNameIsAClearErrorAndTheLandmarksAreStillWritten) {
  const fs::path dir = testing::FreshTestDir("truth_long");
  const std::string long_name(300, 'n');  // longer than a file name may be (255)
  const Status s = WriteTruthFiles(dir.string(), TwoRobotsAndATag(long_name, "Robot2"));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().Message().find("300 bytes long"), std::string::npos) << s.error().Message();
  EXPECT_NE(testing::ReadText(dir / "landmarks.csv").find("rfid,10000"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "Robot2.tum"));
}

TEST(WriteTruthFiles, NamesThatMakeOneFileAreAClearErrorNotOneFileForTwoRobots) {
  const fs::path dir = testing::FreshTestDir("truth_clash");
  const Status s = WriteTruthFiles(dir.string(), TwoRobotsAndATag("a/b", "a_b"));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().Message().find("same file name 'a_b'"), std::string::npos)
      << s.error().Message();
  // The first in name order keeps the file: a/b's pose (1, 2), not a_b's (3, 4).
  EXPECT_EQ(testing::ReadText(dir / "a_b.tum").rfind("1.000000 1.000000 2.000000", 0), 0u)
      << testing::ReadText(dir / "a_b.tum");
  EXPECT_TRUE(fs::exists(dir / "landmarks.csv"));
}

}  // namespace
}  // namespace manifold::sim

#include "io/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "support/files.h"

namespace manifold::io {
namespace {

std::filesystem::path TempDir() {  // not created yet
  return manifold::testing::FreshTestDir("atomic") / "dir";
}

TEST(AtomicFile, WritesAndReplacesWholeFiles) {
  const auto dir = TempDir();
  const std::string path = (dir / "sub" / "a.txt").string();
  ASSERT_TRUE(WriteFileAtomically(path, "first"));
  ASSERT_TRUE(WriteFileAtomically(path, "second"));
  auto back = ReadFile(path);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(*back, "second");
  // No temporary file is left behind.
  int files = 0;
  for (auto& e : std::filesystem::directory_iterator(dir / "sub")) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, AbandonedWriteLeavesTheOldFile) {
  const auto dir = TempDir();
  const std::string path = (dir / "b.txt").string();
  ASSERT_TRUE(WriteFileAtomically(path, "old"));
  {
    auto f = AtomicFile::Open(path);
    ASSERT_TRUE(f.ok());
    ASSERT_TRUE(f->Write("half-written"));
  }  // destroyed without Commit
  EXPECT_EQ(*ReadFile(path), "old");
  int files = 0;
  for (auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, ReportsUnwritableAndUnreadablePaths) {
  auto r = WriteFileAtomically("/proc/no/such/dir/x", "x");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().Message().find("/proc/no/such/dir"), std::string::npos);
  auto q = ReadFile("/definitely/not/here.txt");
  ASSERT_FALSE(q.ok());
  EXPECT_NE(q.error().where.find("/definitely/not/here.txt"), std::string::npos);
}

// Files read whole are bounded (issue 13: `eval map --map /dev/zero` grew past 4.5 GB), and a
// directory is said to be one.
TEST(ReadFile, ADirectoryAnEndlessDeviceAndATooLargeFileAreClearErrors) {
  const auto dir = manifold::testing::FreshTestDir("readfile");
  const auto dir_error = ReadFile(dir.string());
  ASSERT_FALSE(dir_error.ok());
  EXPECT_NE(dir_error.error().what.find("is a directory"), std::string::npos);
  const auto zero = ReadFile("/dev/zero", 1 << 20);
  ASSERT_FALSE(zero.ok());
  EXPECT_NE(zero.error().what.find("larger than 1048576 bytes"), std::string::npos)
      << zero.error().what;
  const std::string path = manifold::testing::WriteText(dir / "a.txt", std::string(1000, 'x'));
  EXPECT_TRUE(ReadFile(path, 1000).ok());
  EXPECT_FALSE(ReadFile(path, 999).ok());
}

TEST(SafeFileName, KeepsPlainNamesAndNeutralisesPathsAndOddCharacters) {
  EXPECT_EQ(SafeFileName("Robot1"), "Robot1");
  EXPECT_EQ(SafeFileName("alpha-2.b_c"), "alpha-2.b_c");
  EXPECT_EQ(SafeFileName("../../etc/x"), ".._.._etc_x");  // no separator survives
  EXPECT_EQ(SafeFileName("a\\b c"), "a_b_c");
  EXPECT_EQ(SafeFileName(".."), "_");
  EXPECT_EQ(SafeFileName(""), "robot");
}

TEST(FindFileNameClash, NamesTheFirstNameWhoseFileAnEarlierNameMakes) {
  EXPECT_FALSE(FindFileNameClash({}).has_value());
  EXPECT_FALSE(FindFileNameClash({"Robot1", "Robot2", "robot1"}).has_value());
  const auto clash = FindFileNameClash({"x", "a/b", "y", "a_b", "a b"});
  ASSERT_TRUE(clash.has_value());
  EXPECT_EQ(clash->index, 3u);
  EXPECT_EQ(clash->earlier, 1u);
  EXPECT_EQ(clash->file, "a_b");
  const auto same = FindFileNameClash({"A", "B", "A"});
  ASSERT_TRUE(same.has_value());
  EXPECT_EQ(same->index, 2u);
  EXPECT_EQ(same->earlier, 0u);
}

}  // namespace
}  // namespace manifold::io

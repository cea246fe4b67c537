#include "io/relations.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "io/atomic_file.h"

namespace manifold::io {
namespace {

namespace fs = std::filesystem;

std::string TempPath(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "manifold_relations_test";
  fs::create_directories(dir);
  return (dir / name).string();
}

TEST(Relations, ShippedFilesHaveTheDocumentedCounts) {
  const std::pair<const char*, std::size_t> cases[] = {{"mit-csail/mit-csail.relations", 1172},
                                                       {"intel/intel.relations", 2984},
                                                       {"mit-killian/mit-killian.relations", 4677}};
  for (const auto& [file, count] : cases) {
    SCOPED_TRACE(file);
    const std::string path = std::string(MANIFOLD_DATASETS_DIR) + "/" + file;
    if (!fs::exists(path)) GTEST_SKIP() << path << " not found";
    auto rel = ReadRelations(path);
    ASSERT_TRUE(rel.ok()) << rel.error().Message();
    EXPECT_EQ(rel->size(), count);
  }
}

TEST(Relations, IntelFirstLineAndDistinctStamps) {
  const std::string path = std::string(MANIFOLD_DATASETS_DIR) + "/intel/intel.relations";
  if (!fs::exists(path)) GTEST_SKIP() << path << " not found";
  auto rel = ReadRelations(path);
  ASSERT_TRUE(rel.ok());
  // 976052905.167303 976052911.885496 -0.056990 -0.128430 0 0 0 -1.682210
  const Relation& r = rel->front();
  EXPECT_NEAR(r.t1_s, 976052905.167303, 1e-6);
  EXPECT_NEAR(r.t2_s, 976052911.885496, 1e-6);
  EXPECT_NEAR(r.t1_T_t2.x(), -0.056990, 1e-12);
  EXPECT_NEAR(r.t1_T_t2.y(), -0.128430, 1e-12);
  EXPECT_NEAR(r.t1_T_t2.theta(), -1.682210, 1e-12);
  std::set<double> stamps;
  for (const auto& x : *rel) {
    stamps.insert(x.t1_s);
    stamps.insert(x.t2_s);
  }
  EXPECT_EQ(stamps.size(), 1791u);
}

TEST(Relations, CorruptLineIsAnErrorWithItsLineNumber) {
  const std::string path = TempPath("bad.relations");
  ASSERT_TRUE(WriteFileAtomically(path, "1 2 0.1 0 0 0 0 0.2\n\n3 4 0.1 0 0 0 0\n").ok());
  auto rel = ReadRelations(path);
  ASSERT_FALSE(rel.ok());
  EXPECT_NE(rel.error().Message().find("bad.relations:3"), std::string::npos)
      << rel.error().Message();
  EXPECT_FALSE(ReadRelations(TempPath("absent.relations")).ok());
}

}  // namespace
}  // namespace manifold::io

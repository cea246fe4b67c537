#include "io/g2o.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <numbers>

#include "graph/graph.h"

namespace manifold::io {
namespace {

using geometry::SE2;

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("manifold_g2o_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

graph::PoseGraph Sample() {
  graph::PoseGraph g;
  g.vertices = {{0, SE2(0.1, -0.2, 0.3)}, {7, SE2(1.0 / 3.0, 2e-9, -3.0)}};
  Eigen::Matrix3d info;
  info << 10.0, 0.5, 0.25, 0.5, 20.0, -0.125, 0.25, -0.125, 1e6 / 7.0;
  g.edges = {{0, 7, SE2(1.5, -0.25, std::numbers::pi / 7), info}};
  return g;
}

void ExpectSame(const graph::PoseGraph& a, const graph::PoseGraph& b) {
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.edges.size(), b.edges.size());
  for (std::size_t k = 0; k < a.vertices.size(); ++k) {
    EXPECT_EQ(a.vertices[k].id, b.vertices[k].id);
    EXPECT_NEAR(a.vertices[k].pose.x(), b.vertices[k].pose.x(), 1e-15);
    EXPECT_NEAR(a.vertices[k].pose.y(), b.vertices[k].pose.y(), 1e-15);
    EXPECT_NEAR(a.vertices[k].pose.theta(), b.vertices[k].pose.theta(), 1e-15);
  }
  for (std::size_t k = 0; k < a.edges.size(); ++k) {
    EXPECT_EQ(a.edges[k].from, b.edges[k].from);
    EXPECT_EQ(a.edges[k].to, b.edges[k].to);
    EXPECT_NEAR(a.edges[k].delta.x(), b.edges[k].delta.x(), 1e-15);
    EXPECT_NEAR(a.edges[k].delta.theta(), b.edges[k].delta.theta(), 1e-15);
    EXPECT_NEAR((a.edges[k].information - b.edges[k].information).norm(), 0.0, 1e-9);
  }
}

TEST(G2o, FormatThenParseRoundTripsExactly) {
  const auto parsed = ParseG2o(FormatG2o(Sample()));
  ASSERT_TRUE(parsed.ok()) << parsed.error().Message();
  ExpectSame(*parsed, Sample());
}

TEST(G2o, WriteThenReadRoundTripsThroughAFile) {
  const std::string path = TempPath("rt.g2o");
  ASSERT_TRUE(WriteG2o(path, Sample()).ok());
  const auto read = ReadG2o(path);
  ASSERT_TRUE(read.ok()) << read.error().Message();
  ExpectSame(*read, Sample());
  std::filesystem::remove(path);
  EXPECT_FALSE(ReadG2o(path).ok());
}

TEST(G2o, ReadsUpperTriangularInformationAndSkipsCommentsAndFix) {
  const auto g = ParseG2o(
      "# comment\n\nVERTEX_SE2 0 0 0 0\r\nVERTEX_SE2 1 1 0 0\nFIX 0\n"
      "EDGE_SE2 0 1 1 0 0 1 2 3 4 5 6\n");
  ASSERT_TRUE(g.ok()) << g.error().Message();
  ASSERT_EQ(g->edges.size(), 1u);
  const Eigen::Matrix3d& info = g->edges[0].information;
  EXPECT_NEAR(info(0, 1), 2.0, 1e-12);
  EXPECT_NEAR(info(1, 0), 2.0, 1e-12);
  EXPECT_NEAR(info(0, 2), 3.0, 1e-12);
  EXPECT_NEAR(info(2, 0), 3.0, 1e-12);
  EXPECT_NEAR(info(1, 1), 4.0, 1e-12);
  EXPECT_NEAR(info(2, 1), 5.0, 1e-12);
  EXPECT_NEAR(info(2, 2), 6.0, 1e-12);
}

TEST(G2o, MalformedLinesNameTheirLineNumber) {
  const std::string ok = "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\n";
  const struct {
    std::string text;
    std::string where;
  } cases[] = {
      {ok + "EDGE_SE2 0 1 1 0 0 1 0 0 1 0\n", "f.g2o:3"},      // one field short
      {ok + "EDGE_SE2 0 1 1 0 0 1 0 0 1 0 1 9\n", "f.g2o:3"},  // one too many
      {"VERTEX_SE2 0 0 0 abc\n", "f.g2o:1"},
      {"VERTEX_SE2 0.5 0 0 0\n", "f.g2o:1"},
      {"VERTEX_SE2 0 nan 0 0\n", "f.g2o:1"},
      {ok + "\nVERTEX_XY 2 1 1\n", "f.g2o:4"},
  };
  for (const auto& c : cases) {
    const auto g = ParseG2o(c.text, "f.g2o");
    ASSERT_FALSE(g.ok()) << c.text;
    EXPECT_EQ(g.error().where, c.where) << c.text << g.error().Message();
  }
  const auto dangling = ParseG2o(ok + "EDGE_SE2 0 5 1 0 0 1 0 0 1 0 1\n", "f.g2o");
  ASSERT_FALSE(dangling.ok());
  EXPECT_NE(dangling.error().Message().find("unknown vertex"), std::string::npos);
}

TEST(G2o, ExportsTheManifoldGraphWithAnIdMapping) {
  graph::Graph g;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Identity() * 0.01;
  const NodeId b0 = *g.AddNode({RobotId{1}, 0.0, SE2(5, 0, 0), nullptr, {}});
  const NodeId a0 = *g.AddNode({RobotId{0}, 0.0, SE2(), nullptr, {}});
  const NodeId a1 =
      *g.AddLinkedNode({RobotId{0}, 0.0, SE2(1, 0, 0), nullptr, {}}, a0, SE2(1, 0, 0), cov);
  ASSERT_TRUE(g.AddLink({a1, b0, SE2(4, 0, 0), cov, graph::LinkKind::kLoopClosure}).ok());
  const auto exported = FormatGraphG2o(*g.Snapshot());
  ASSERT_TRUE(exported.ok());
  ASSERT_EQ(exported->node_ids, (std::vector<NodeId>{a0, a1, b0}));
  const auto back = ParseG2o(exported->text);
  ASSERT_TRUE(back.ok());
  ASSERT_EQ(back->edges.size(), 2u);
  EXPECT_EQ(back->edges[1].from, 1);
  EXPECT_EQ(back->edges[1].to, 2);
  EXPECT_NEAR(back->edges[1].information(0, 0), 100.0, 1e-9);
  EXPECT_NEAR(back->vertices[2].pose.x(), 5.0, 1e-12);
  const std::string path = TempPath("graph.g2o");
  ASSERT_TRUE(WriteGraphG2o(path, *g.Snapshot()).ok());
  EXPECT_TRUE(ReadG2o(path).ok());
  std::filesystem::remove(path);
}

TEST(G2o, ReadsTheMitDataset) {
  const std::string path = std::string(MANIFOLD_DATASETS_DIR) + "/posegraphs/input_MITb_g2o.g2o";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " absent";
  const auto g = ReadG2o(path);
  ASSERT_TRUE(g.ok()) << g.error().Message();
  EXPECT_EQ(g->vertices.size(), 808u);
  EXPECT_EQ(g->edges.size(), 827u);
}

}  // namespace
}  // namespace manifold::io

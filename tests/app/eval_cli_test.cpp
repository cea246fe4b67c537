// `manifold eval map` against the simulator's own worlds: a world compared with itself is
// perfect, the same map shifted by 0.3 m in x and y is not, and bad input is exit code 2.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

namespace {

namespace fs = std::filesystem;

struct CommandRun {
  int exit_code = -1;
  std::string out;
};

CommandRun Manifold(const std::string& args) {
  CommandRun r;
  const std::string cmd = std::string(MANIFOLD_BINARY) + " " + args + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p) != nullptr) r.out += buf.data();
  const int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

double Figure(const std::string& out, const std::string& name) {
  std::smatch m;
  if (!std::regex_search(out, m, std::regex(name + R"(\s+([0-9.]+))"))) return -1.0;
  return std::stod(m[1]);
}

const std::string kWorld = std::string(MANIFOLD_SOURCE_DIR) + "/maps/testroom/world.yaml";

TEST(EvalMap, AWorldAgainstItselfIsPerfect) {
  const CommandRun r = Manifold("eval map --map " + kWorld + " --world " + kWorld);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NEAR(Figure(r.out, "coverage"), 1.0, 1e-4) << r.out;
  EXPECT_NEAR(Figure(r.out, "precision"), 1.0, 1e-4) << r.out;
  EXPECT_NEAR(Figure(r.out, "wall recall"), 1.0, 1e-4) << r.out;
}

TEST(EvalMap, AShiftedMapLosesPrecision) {
  const fs::path dir = fs::temp_directory_path() / ("manifold_eval_map_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::copy_file(fs::path(kWorld).parent_path() / "map.pgm", dir / "map.pgm",
                fs::copy_options::overwrite_existing);
  std::ofstream(dir / "map.yaml") << "image: map.pgm\nresolution: 0.05\norigin: [0.3, 0.3, 0.0]\n"
                                     "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  const CommandRun r = Manifold("eval map --map " + (dir / "map.yaml").string() + " --world " + kWorld);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_LT(Figure(r.out, "precision"), 0.5) << r.out;
  EXPECT_GT(Figure(r.out, "precision"), 0.0) << r.out;
  fs::remove_all(dir);
}

TEST(EvalMap, MissingInputIsExitCode2NamingTheFile) {
  const CommandRun r = Manifold("eval map --map /no/such/map.yaml --world " + kWorld);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("/no/such/map.yaml"), std::string::npos) << r.out;
}

}  // namespace

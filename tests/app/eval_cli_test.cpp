// `manifold eval map` against the simulator's own worlds: a world compared with itself is
// perfect, the same map shifted by 0.3 m in x and y is not, and bad input is exit code 2.
// `manifold eval trajectory` on hand-written TUM files whose ATE is known in closed form.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>
#include "support/command.h"
#include "support/files.h"

namespace {

namespace fs = std::filesystem;

using manifold::testing::CommandRun;

CommandRun Manifold(const std::string& args) {
  return manifold::testing::RunCommand(std::string(MANIFOLD_BINARY) + " " + args);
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
  const fs::path dir = manifold::testing::FreshTestDir("eval_map");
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

// A TUM file of poses (t, x, y, yaw).
void WriteTum(const fs::path& path, const std::vector<std::array<double, 4>>& poses) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path);
  out << "# t x y z qx qy qz qw\n";
  for (const auto& p : poses) {
    out << p[0] << " " << p[1] << " " << p[2] << " 0 0 0 " << std::sin(p[3] / 2) << " "
        << std::cos(p[3] / 2) << "\n";
  }
}

// Truth: ten poses along x at 5 Hz. Alpha's estimate is 0.1 m off in y everywhere (ATE RMSE
// 0.1, and 0 after alignment); Bravo's alternates +0.1 and -0.3 m in y (RMSE sqrt(0.05), mean
// 0.2, max 0.3). Estimate stamps lag the truth by 10 ms.
class EvalTrajectory : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = manifold::testing::FreshTestDir("eval_cli");
    std::vector<std::array<double, 4>> truth, alpha, bravo;
    for (int i = 0; i < 10; ++i) {
      const double t = 100.0 + 0.2 * i;
      truth.push_back({t, 1.0 * i, 0.0, 0.0});
      alpha.push_back({t + 0.01, 1.0 * i, 0.1, 0.0});
      bravo.push_back({t + 0.01, 1.0 * i, i % 2 == 0 ? 0.1 : -0.3, 0.0});
    }
    WriteTum(truth_dir() / "Alpha.tum", truth);
    WriteTum(truth_dir() / "Bravo.tum", truth);
    std::ofstream(truth_dir() / "landmarks.csv") << "type,id,x,y\n";
    WriteTum(trajectories() / "Alpha.tum", alpha);
    WriteTum(trajectories() / "Bravo.tum", bravo);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path truth_dir() const { return dir_ / "truth"; }
  fs::path trajectories() const { return dir_ / "out" / "trajectories"; }
  CommandRun Eval(const std::string& trajectories, const std::string& extra = "") const {
    return Manifold("eval trajectory --trajectories " + trajectories + " --truth " +
                    truth_dir().string() + " " + extra);
  }

  fs::path dir_;
};

TEST_F(EvalTrajectory, ReportsEveryRobotAndTheWorst) {
  const CommandRun r = Eval(trajectories().string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NEAR(Figure(r.out, R"(Alpha\s+ATE RMSE)"), 0.1, 1e-4) << r.out;
  EXPECT_NEAR(Figure(r.out, R"(Bravo\s+ATE RMSE)"), std::sqrt(0.05), 1e-4) << r.out;
  EXPECT_NEAR(Figure(r.out, R"(Bravo\s+ATE RMSE [0-9.]+ m, mean)"), 0.2, 1e-4) << r.out;
  EXPECT_NEAR(Figure(r.out, R"(Bravo.*max)"), 0.3, 1e-4) << r.out;
  EXPECT_NEAR(Figure(r.out, "worst ATE RMSE"), std::sqrt(0.05), 1e-4) << r.out;
  EXPECT_NE(r.out.find("(Bravo)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("10 of 10 truth poses matched"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("landmarks"), std::string::npos) << r.out;
}

TEST_F(EvalTrajectory, AlignRemovesAConstantOffset) {
  const CommandRun r = Eval(trajectories().string(), "--align");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NEAR(Figure(r.out, R"(Alpha\s+ATE RMSE)"), 0.1, 1e-4) << r.out;
  EXPECT_NEAR(Figure(r.out, R"(Alpha aligned\s+ATE RMSE)"), 0.0, 1e-4) << r.out;
  // Bravo's mean offset (-0.1 m) goes; +-0.2 m stays (a slight rotation takes a little more).
  EXPECT_LT(Figure(r.out, R"(Bravo aligned\s+ATE RMSE)"), 0.2 + 1e-4) << r.out;
  EXPECT_GT(Figure(r.out, R"(Bravo aligned\s+ATE RMSE)"), 0.15) << r.out;
  EXPECT_GE(Figure(r.out, "worst aligned ATE RMSE"), 0.0) << r.out;
}

TEST_F(EvalTrajectory, TakesOneFileOrTheOutputFolder) {
  const CommandRun one = Eval((trajectories() / "Alpha.tum").string());
  ASSERT_EQ(one.exit_code, 0) << one.out;
  EXPECT_NEAR(Figure(one.out, "worst ATE RMSE"), 0.1, 1e-4) << one.out;
  EXPECT_EQ(one.out.find("Bravo"), std::string::npos) << one.out;
  const CommandRun folder = Eval((dir_ / "out").string());
  ASSERT_EQ(folder.exit_code, 0) << folder.out;
  EXPECT_NEAR(Figure(folder.out, "worst ATE RMSE"), std::sqrt(0.05), 1e-4) << folder.out;
}

TEST_F(EvalTrajectory, ARobotWithoutTruthOrMatchesIsExitCode1) {
  WriteTum(trajectories() / "Charlie.tum", {{100.0, 0.0, 0.0, 0.0}});
  const CommandRun r = Eval(trajectories().string());
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("Charlie"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no truth"), std::string::npos) << r.out;
  EXPECT_NEAR(Figure(r.out, R"(Alpha\s+ATE RMSE)"), 0.1, 1e-4) << r.out;  // still reported
  // Stamps 10 ms apart do not match within 1 ms.
  const CommandRun strict = Eval((trajectories() / "Alpha.tum").string(), "--max-time-diff 0.001");
  EXPECT_EQ(strict.exit_code, 1) << strict.out;
  EXPECT_NE(strict.out.find("no pose within"), std::string::npos) << strict.out;
}

TEST_F(EvalTrajectory, BadInputIsExitCode2NamingTheFile) {
  const CommandRun missing = Eval((dir_ / "no_such").string());
  EXPECT_EQ(missing.exit_code, 2) << missing.out;
  EXPECT_NE(missing.out.find((dir_ / "no_such").string()), std::string::npos) << missing.out;
  const CommandRun no_truth = Manifold("eval trajectory --trajectories " + trajectories().string() +
                                       " --truth " + (dir_ / "no_truth").string());
  EXPECT_EQ(no_truth.exit_code, 2) << no_truth.out;
  EXPECT_NE(no_truth.out.find((dir_ / "no_truth").string()), std::string::npos) << no_truth.out;
  std::ofstream(trajectories() / "Bravo.tum") << "100.0 1 2 three 0 0 0 1\n";
  const CommandRun corrupt = Eval(trajectories().string());
  EXPECT_EQ(corrupt.exit_code, 2) << corrupt.out;
  EXPECT_NE(corrupt.out.find((trajectories() / "Bravo.tum").string()), std::string::npos)
      << corrupt.out;
  fs::create_directories(dir_ / "empty");
  const CommandRun empty = Eval((dir_ / "empty").string());
  EXPECT_EQ(empty.exit_code, 2) << empty.out;
  EXPECT_NE(empty.out.find("no .tum files"), std::string::npos) << empty.out;
}

// Poses are paired by time: a trajectory whose stamps are all zero, or that go back, is refused
// (exit 2, naming the file and why; the replay's rule, io::ClassifyTimes), not paired with
// whatever lies nearest.
TEST_F(EvalTrajectory, EvalPosesRefusesStampsThatCannotPairPoses) {
  const fs::path zero = dir_ / "zero.tum", back = dir_ / "back.tum";
  WriteTum(zero, {{0.0, 0.0, 0.0, 0.0}, {0.0, 1.0, 0.0, 0.0}, {0.0, 2.0, 0.0, 0.0}});
  WriteTum(back, {{5.0, 0.0, 0.0, 0.0}, {6.0, 1.0, 0.0, 0.0}, {1.0, 2.0, 0.0, 0.0}});
  const std::string truth = (truth_dir() / "Alpha.tum").string();
  const CommandRun z = Manifold("eval poses --trajectory " + zero.string() + " --reference " + truth);
  EXPECT_EQ(z.exit_code, 2) << z.out;
  EXPECT_NE(z.out.find("zero.tum: cannot pair poses by time: the stamps are all zero"),
            std::string::npos) << z.out;
  const CommandRun b = Manifold("eval poses --trajectory " + truth + " --reference " + back.string());
  EXPECT_EQ(b.exit_code, 2) << b.out;
  EXPECT_NE(b.out.find("back.tum: cannot pair poses by time: the stamps are not increasing"),
            std::string::npos) << b.out;
  const CommandRun ok = Manifold("eval poses --trajectory " + (trajectories() / "Alpha.tum").string() +
                                 " --reference " + truth);
  EXPECT_EQ(ok.exit_code, 0) << ok.out;
}

}  // namespace

// `manifold sim` as a process: exit codes, the messages it prints, --duration and --truth-out.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "test_client.h"
#include "support/files.h"

namespace manifold::sim::server::testing {
namespace {

namespace fs = std::filesystem;

struct Outcome {
  int exit_code = -1;  // -1: killed after the timeout
  std::string out;
  std::string err;
};


// Runs MANIFOLD_BINARY with args; kills it after `timeout`.
Outcome RunManifold(const std::vector<std::string>& args, std::chrono::milliseconds timeout,
                    const fs::path& dir) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (!std::freopen(out.c_str(), "w", stdout) || !std::freopen(err.c_str(), "w", stderr))
      _exit(127);
    std::vector<char*> argv;
    std::string binary = MANIFOLD_BINARY;
    argv.push_back(binary.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(binary.c_str(), argv.data());
    _exit(127);
  }
  Outcome outcome;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  while (true) {
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      break;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(10ms);
  }
  outcome.out = manifold::testing::ReadText(out);
  outcome.err = manifold::testing::ReadText(err);
  return outcome;
}

class SimCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = manifold::testing::FreshTestDir("sim_cli");
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  const std::string world_ = std::string(MANIFOLD_SOURCE_DIR) + "/maps/testroom/world.yaml";
};

TEST_F(SimCliTest, MissingWorldFileExitsTwoNamingTheFile) {
  const std::string missing = (dir_ / "no_such_world.yaml").string();
  const Outcome o = RunManifold({"sim", "--world", missing, "--port", "0"}, 5s, dir_);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("no_such_world.yaml"), std::string::npos) << o.err;
}

TEST_F(SimCliTest, BadKeyInWorldExitsTwoNamingFileAndKey) {
  if (!fs::exists(world_)) GTEST_SKIP() << "no " << world_;
  // A copy of the testroom with an unknown key, beside its image.
  const fs::path copy =
      fs::path(world_).parent_path() / ("bad_key_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(copy) << manifold::testing::ReadText(world_) << "\nno_such_key: 1\n";
  const Outcome o = RunManifold({"sim", "--world", copy.string(), "--port", "0"}, 5s, dir_);
  fs::remove(copy);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find(copy.filename().string()), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("no_such_key"), std::string::npos) << o.err;
}

TEST_F(SimCliTest, DurationEndsTheServerWithExitZeroAndWritesTruth) {
  if (!fs::exists(world_)) GTEST_SKIP() << "no " << world_;
  const fs::path port_file = dir_ / "port";
  const fs::path truth = dir_ / "truth";
  std::thread client([&] {
    // Connect as soon as the port is known and spawn one robot.
    const auto end = std::chrono::steady_clock::now() + 3s;
    while (!fs::exists(port_file) && std::chrono::steady_clock::now() < end)
      std::this_thread::sleep_for(5ms);
    const int port = std::atoi(manifold::testing::ReadText(port_file).c_str());
    TestClient c;
    if (port <= 0 || !c.Connect(static_cast<std::uint16_t>(port))) return;
    c.SendLine("GETSTARTPOSES");
    const auto poses = c.WaitForPrefix("NFO {StartPoses");
    if (!poses) return;
    // The first tag follows "{StartPoses n} {".
    const auto open = poses->find('{', poses->find('}'));
    const auto tag = poses->substr(open + 1, poses->find(' ', open) - open - 1);
    c.SendLine("INIT {ClassName USARBot.P2AT} {Name Cli1} {Start " + tag + "}");
    c.WaitForClose(4s);
  });
  const Outcome o = RunManifold(
      {"sim", "--world", world_, "--port", "0", "--time-scale", "20", "--duration", "20",
       "--port-file", port_file.string(), "--truth-out", truth.string(), "--seed", "3"},
      5s, dir_);
  client.join();
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find("manifold sim: serving world"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("INIT {ClassName USARBot.P2AT}"), std::string::npos) << o.out;
  EXPECT_TRUE(fs::exists(truth / "landmarks.csv"));
  const std::string tum = manifold::testing::ReadText(truth / "Cli1.tum");
  EXPECT_GT(std::count(tum.begin(), tum.end(), '\n'), 50) << "20 s at 5 Hz, less the start-up";
}

}  // namespace
}  // namespace manifold::sim::server::testing

// `manifold sim` as a process: exit codes, the messages it prints, --duration and --truth-out.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "test_client.h"
#include "support/files.h"

namespace manifold::sim::server::testing {
namespace {

namespace fs = std::filesystem;
using manifold::testing::ReadText;

struct Outcome {
  int exit_code = -1;  // -1: killed after the timeout
  std::string out;
  std::string err;
};


// Starts MANIFOLD_BINARY with args, its output going to dir/stdout.txt and dir/stderr.txt;
// max_files > 0 lowers its file descriptor limit (RLIMIT_NOFILE) first.
pid_t StartManifold(const std::vector<std::string>& args, const fs::path& dir, int max_files = 0) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (!std::freopen(out.c_str(), "w", stdout) || !std::freopen(err.c_str(), "w", stderr))
      _exit(127);
    if (max_files > 0) {
      const rlimit limit{static_cast<rlim_t>(max_files), static_cast<rlim_t>(max_files)};
      if (::setrlimit(RLIMIT_NOFILE, &limit) != 0) _exit(126);
    }
    std::vector<char*> argv;
    std::string binary = MANIFOLD_BINARY;
    argv.push_back(binary.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(binary.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

// Runs MANIFOLD_BINARY with args; kills it after `timeout`.
Outcome RunManifold(const std::vector<std::string>& args, std::chrono::milliseconds timeout,
                    const fs::path& dir) {
  const pid_t pid = StartManifold(args, dir);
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
  outcome.out = manifold::testing::ReadText(dir / "stdout.txt");
  outcome.err = manifold::testing::ReadText(dir / "stderr.txt");
  return outcome;
}

// CPU seconds (user + system) a process has used, from /proc/<pid>/stat; -1 when unreadable.
double CpuSeconds(pid_t pid) {
  const std::string stat = ReadText("/proc/" + std::to_string(pid) + "/stat");
  const auto close = stat.rfind(')');
  if (close == std::string::npos) return -1.0;
  std::istringstream fields(stat.substr(close + 2));
  std::string field;
  long ticks = 0;
  for (int i = 3; i <= 15 && fields >> field; ++i) {
    if (i == 14 || i == 15) ticks += std::atol(field.c_str());  // utime, stime
  }
  return static_cast<double>(ticks) / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

// The port a --port-file names once it exists, or 0.
int WaitForPort(const fs::path& port_file, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!fs::exists(port_file) && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(5ms);
  }
  return std::atoi(ReadText(port_file).c_str());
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

TEST_F(SimCliTest, DialectFlagPicksTheWireLayout) {
  if (!fs::exists(world_)) GTEST_SKIP() << "no " << world_;
  for (const char* dialect : {"udk", "ut2004"}) {
    const fs::path port_file = dir_ / (std::string(dialect) + ".port");
    const pid_t pid = StartManifold({"sim", "--world", world_, "--port", "0", "--time-scale", "10",
                                     "--dialect", dialect, "--port-file", port_file.string()},
                                    dir_);
    const int port = WaitForPort(port_file, 3s);
    TestClient c;
    ASSERT_TRUE(port > 0 && c.Connect(static_cast<std::uint16_t>(port))) << dialect;
    c.SendLine("GETSTARTPOSES");
    const auto poses = c.WaitForPrefix("NFO {StartPoses");
    ASSERT_TRUE(poses);
    // UDK: {Start1 x,y,z r,p,y Start2 ...}; UT2004: {Name Start1 Location ..} per pose.
    EXPECT_EQ(poses->find("{Name ") != std::string::npos, std::string(dialect) == "ut2004")
        << *poses;
    const auto open = poses->find(std::string(dialect) == "udk" ? "} {" : "{Name ");
    const auto tag_at = open + (std::string(dialect) == "udk" ? 3 : 6);
    const std::string tag = poses->substr(tag_at, poses->find(' ', tag_at) - tag_at);
    c.SendLine("INIT {ClassName USARBot.P2AT} {Name D1} {Start " + tag + "}");
    const auto sta = c.WaitForPrefix("STA ");
    ASSERT_TRUE(sta) << dialect;
    EXPECT_EQ(sta->find("{View -1}") != std::string::npos, std::string(dialect) == "ut2004")
        << *sta;
    ::kill(pid, SIGTERM);
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << dialect;
    EXPECT_NE(ReadText(dir_ / "stdout.txt").find(std::string(dialect) + " dialect"),
              std::string::npos);
  }
}

// Issue 13: at its file descriptor limit the server used to spin in accept at 100% CPU writing
// "accept failed" 10 MB/s; now it backs off (and logs at most a few lines a second).
TEST_F(SimCliTest, AcceptBacksOffAtTheFileDescriptorLimit) {
  if (!fs::exists(world_)) GTEST_SKIP() << "no " << world_;
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  // The sanitizers' runtime needs descriptors of its own (UBSan's vptr check probes memory
  // through a pipe: with none left it reports a valid object as having an invalid vptr), and
  // this test takes them all on purpose; the CPU bound also means little in a sanitized build.
  GTEST_SKIP() << "runs in the Release suite: the sanitizers need file descriptors it exhausts";
#endif
  const fs::path port_file = dir_ / "port";
  const pid_t pid =
      StartManifold({"sim", "--world", world_, "--port", "0", "--port-file", port_file.string()},
                    dir_, /*max_files=*/24);
  const int port = WaitForPort(port_file, 3s);
  ASSERT_GT(port, 0);
  std::vector<std::unique_ptr<TestClient>> clients;
  for (int i = 0; i < 40; ++i) {  // more than the server has descriptors for
    clients.push_back(std::make_unique<TestClient>());
    clients.back()->Connect(static_cast<std::uint16_t>(port), 0, 200ms);
  }
  const double cpu_before = CpuSeconds(pid);
  std::this_thread::sleep_for(2s);
  const double cpu = CpuSeconds(pid) - cpu_before;
  clients.clear();  // descriptors free again: the server accepts once more
  TestClient late;
  const bool served =
      late.Connect(static_cast<std::uint16_t>(port)) && late.WaitForPrefix("NFO", 3s).has_value();
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const std::string err = ReadText(dir_ / "stderr.txt") + ReadText(dir_ / "stdout.txt");
  std::size_t failed = 0;
  for (std::size_t at = err.find("accept failed"); at != std::string::npos;
       at = err.find("accept failed", at + 1)) {
    ++failed;
  }
  EXPECT_GE(cpu_before, 0.0);
  EXPECT_LT(cpu, 0.5) << "a spinning accept loop burns the whole 2 s";
  EXPECT_GT(failed, 0u) << err.substr(0, 2000);
  EXPECT_LT(failed, 40u) << "rate-limited: 5 a second at most";
  EXPECT_TRUE(served) << "accepts again once descriptors are free";
}

}  // namespace
}  // namespace manifold::sim::server::testing

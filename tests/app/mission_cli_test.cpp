// `manifold mission` and `manifold sim` as processes, as an operator runs them: SIGTERM stops
// the robots, writes the outputs and exits 0; bad flags and files are exit 2 with a message.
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

#include "support/files.h"
#include "ws_client.h"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// Waits (at most 10 s) until the file has more than `lines` lines: a mission under way.
void WaitForLines(const fs::path& file, std::size_t lines) {
  for (int i = 0; i < 1000; ++i) {
    std::ifstream in(file);
    std::size_t n = 0;
    for (std::string l; std::getline(in, l);) ++n;
    if (n > lines) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

// Starts MANIFOLD_BINARY with args, stdout/stderr to files in dir.
pid_t Spawn(const std::vector<std::string>& args, const fs::path& dir, const std::string& tag) {
  const fs::path out = dir / (tag + ".out"), err = dir / (tag + ".err");
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (!std::freopen(out.c_str(), "w", stdout) || !std::freopen(err.c_str(), "w", stderr)) {
      _exit(127);
    }
    std::vector<std::string> copy = args;
    std::string binary = MANIFOLD_BINARY;
    std::vector<char*> argv{binary.data()};
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(binary.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

// Waits for the process; its exit code, or -1 when it had to be killed after `timeout`.
int Wait(pid_t pid, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::this_thread::sleep_for(10ms);
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return -1;
}

class MissionCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = manifold::testing::FreshTestDir("mission_cli");
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(MissionCli, SigtermStopsTheRobotsWritesTheOutputsAndExitsZero) {
  const std::string world = std::string(MANIFOLD_SOURCE_DIR) + "/maps/testroom/world.yaml";
  const pid_t sim = Spawn({"sim", "--world", world, "--port", "0", "--port-file",
                           (dir_ / "port").string(), "--time-scale", "4"},
                          dir_, "sim");
  for (int i = 0; i < 500 && manifold::testing::ReadText(dir_ / "port").empty(); ++i) std::this_thread::sleep_for(10ms);
  const std::string port = manifold::testing::ReadText(dir_ / "port");
  ASSERT_FALSE(port.empty()) << manifold::testing::ReadText(dir_ / "sim.err");
  const fs::path out = dir_ / "out";
  const pid_t mission =
      Spawn({"mission", "--server", "127.0.0.1:" + port.substr(0, port.find('\n')), "--robots", "2",
             "--duration", "1000", "--out", out.string(), "--web", "127.0.0.1:0", "--web-token",
             "cli-token"},
            dir_, "mission");
  // Let it run until the recording has a few hundred lines, then stop it like an operator.
  WaitForLines(out / "session.log", 300);
  // The operator's page, where the mission said it is.
  const std::string said = manifold::testing::ReadText(dir_ / "mission.out");
  const std::string prefix = "operator view: http://127.0.0.1:";
  const std::size_t at = said.find(prefix);
  ASSERT_NE(at, std::string::npos) << said;
  const int web_port = std::stoi(said.substr(at + prefix.size()));
  EXPECT_NE(said.find("/?token=cli-token", at), std::string::npos) << said;
  const auto page =
      manifold::web::testing::WsClient::Get(static_cast<std::uint16_t>(web_port), "/");
  EXPECT_EQ(page.status, 200);
  EXPECT_NE(page.body.find("manifold"), std::string::npos);
  ::kill(mission, SIGTERM);
  const int code = Wait(mission, 20s);
  ::kill(sim, SIGINT);
  EXPECT_EQ(Wait(sim, 10s), 0);
  EXPECT_EQ(code, 0) << manifold::testing::ReadText(dir_ / "mission.err");
  EXPECT_NE(manifold::testing::ReadText(dir_ / "mission.out").find("mission ended (stop requested)"), std::string::npos)
      << manifold::testing::ReadText(dir_ / "mission.out");
  for (const char* f : {"map.png", "map.yaml", "map.pgm", "graph.g2o", "summary.yaml",
                        "landmarks.csv", "trajectories/Robot1.tum", "trajectories/Robot2.tum"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  // The recording ends with the DRIVE that stopped the robots.
  const std::string log = manifold::testing::ReadText(out / "session.log");
  EXPECT_NE(log.rfind("> DRIVE {Left 0.0000} {Right 0.0000}"), std::string::npos);
  // `manifold replay` of the recording, with no flags beyond the folder, uses the live SLAM
  // settings and gives back the mission's trajectories and map, byte for byte.
  const fs::path again = dir_ / "replay";
  const pid_t replay = Spawn({"replay", (out / "session.log").string(), "--out", again.string()},
                             dir_, "replay");
  ASSERT_EQ(Wait(replay, 60s), 0) << manifold::testing::ReadText(dir_ / "replay.err");
  for (const char* f : {"trajectories/Robot1.tum", "trajectories/Robot2.tum", "map.pgm"}) {
    EXPECT_EQ(manifold::testing::ReadText(again / f), manifold::testing::ReadText(out / f)) << f;
  }
}

// A second SIGINT while the mission stops exits at once (code 130), and the session.log it
// leaves is whole (every record ends in a line break, the last one says it was given up) and
// replays.
TEST_F(MissionCli, ASecondSigintExitsAtOnceWithAWholeSessionLogThatReplays) {
  const std::string world = std::string(MANIFOLD_SOURCE_DIR) + "/maps/testroom/world.yaml";
  const pid_t sim = Spawn({"sim", "--world", world, "--port", "0", "--port-file",
                           (dir_ / "port").string(), "--time-scale", "4"},
                          dir_, "sim");
  for (int i = 0; i < 500 && manifold::testing::ReadText(dir_ / "port").empty(); ++i) {
    std::this_thread::sleep_for(10ms);
  }
  const std::string port = manifold::testing::ReadText(dir_ / "port");
  ASSERT_FALSE(port.empty()) << manifold::testing::ReadText(dir_ / "sim.err");
  const fs::path out = dir_ / "out";
  const pid_t mission =
      Spawn({"mission", "--server", "127.0.0.1:" + port.substr(0, port.find('\n')), "--robots",
             "2", "--duration", "1000", "--out", out.string(), "--web", "off"},
            dir_, "mission");
  WaitForLines(out / "session.log", 300);
  ::kill(mission, SIGINT);
  // The second while the first is being handled (stopping takes at least its 0.2 s for the last
  // DRIVE to reach the server, then the SLAM drain, loop closing and the outputs).
  std::this_thread::sleep_for(30ms);
  ::kill(mission, SIGINT);
  const auto t0 = std::chrono::steady_clock::now();
  const int code = Wait(mission, 20s);
  const double exit_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ::kill(sim, SIGINT);
  EXPECT_EQ(Wait(sim, 10s), 0);
  EXPECT_EQ(code, 130) << manifold::testing::ReadText(dir_ / "mission.err");
  EXPECT_LT(exit_s, 2.0);  // a poll of 10 ms, then one fsync
  EXPECT_NE(manifold::testing::ReadText(dir_ / "mission.err").find("second stop signal"),
            std::string::npos);
  const std::string log = manifold::testing::ReadText(out / "session.log");
  ASSERT_FALSE(log.empty());
  EXPECT_EQ(log.back(), '\n');
  const std::size_t last = log.rfind('\n', log.size() - 2);
  EXPECT_EQ(log.substr(last + 1).rfind("# aborted", 0), 0u) << log.substr(last + 1);
  const fs::path again = dir_ / "replay";
  const pid_t replay =
      Spawn({"replay", (out / "session.log").string(), "--out", again.string()}, dir_, "replay");
  ASSERT_EQ(Wait(replay, 60s), 0) << manifold::testing::ReadText(dir_ / "replay.err");
  const std::string replayed = manifold::testing::ReadText(dir_ / "replay.out");
  EXPECT_NE(replayed.find("; 0 lines skipped"), std::string::npos) << replayed;  // no half record
  for (const char* f : {"trajectories/Robot1.tum", "trajectories/Robot2.tum", "map.pgm"}) {
    EXPECT_TRUE(fs::exists(again / f)) << f;
  }
}

TEST_F(MissionCli, BadServerAndMissionFileAreExitTwoWithAMessage) {
  const pid_t bad_server = Spawn({"mission", "--server", "localhost", "--out", (dir_ / "a").string()},
                                 dir_, "bad_server");
  EXPECT_EQ(Wait(bad_server, 10s), 2);
  // The log goes to stdout or stderr depending on the logger: look at both.
  EXPECT_NE((manifold::testing::ReadText(dir_ / "bad_server.out") + manifold::testing::ReadText(dir_ / "bad_server.err")).find("--server"),
            std::string::npos);
  { std::ofstream(dir_ / "m.yaml") << "duration_s: -3\n"; }
  const pid_t bad_file = Spawn({"mission", "--config", (dir_ / "m.yaml").string(), "--out",
                                (dir_ / "b").string()},
                               dir_, "bad_file");
  EXPECT_EQ(Wait(bad_file, 10s), 2);
  const std::string said = manifold::testing::ReadText(dir_ / "bad_file.out") + manifold::testing::ReadText(dir_ / "bad_file.err");
  EXPECT_NE(said.find("duration_s"), std::string::npos) << said;
  // The page's flags.
  const struct {
    std::vector<std::string> flags;
    const char* named;
  } bad_web[] = {{{"--web", "127.0.0.1:99999"}, "--web"},
                 {{"--web", "::1:8080"}, "--web"},
                 {{"--web-token", "a&b"}, "--web-token"}};
  int i = 0;
  for (const auto& b : bad_web) {
    const std::string tag = "bad_web" + std::to_string(i++);
    std::vector<std::string> args{"mission", "--out", (dir_ / tag).string()};
    args.insert(args.end(), b.flags.begin(), b.flags.end());
    EXPECT_EQ(Wait(Spawn(args, dir_, tag), 10s), 2) << b.flags[1];
    const std::string text = manifold::testing::ReadText(dir_ / (tag + ".out")) +
                             manifold::testing::ReadText(dir_ / (tag + ".err"));
    EXPECT_NE(text.find(b.named), std::string::npos) << text;
  }
}

TEST_F(MissionCli, WebOffServesNoPage) {
  const pid_t mission = Spawn({"mission", "--server", "127.0.0.1:1", "--startup-timeout", "0.5",
                               "--web", "off", "--out", (dir_ / "out").string()},
                              dir_, "off");
  EXPECT_EQ(Wait(mission, 10s), 1);  // no server to map
  const std::string text =
      manifold::testing::ReadText(dir_ / "off.out") + manifold::testing::ReadText(dir_ / "off.err");
  EXPECT_EQ(text.find("operator view"), std::string::npos) << text;
  EXPECT_NE(text.find("no start poses"), std::string::npos) << text;
}

// --force replaces a previous run: its session.log and every output manifold wrote (a previous
// run's trajectories of other robots stayed beside the new ones), nothing else in the folder.
// Without --force the previous run is left alone. No server: the mission fails after its start,
// the folder is replaced all the same (its session.log was already).
TEST_F(MissionCli, ForceReplacesThePreviousOutputsAndNothingElse) {
  const fs::path out = dir_ / "out";
  fs::create_directories(out / "trajectories");
  for (const char* f : {"session.log", "map.png", "summary.yaml", "trajectories/Old.tum"}) {
    manifold::testing::WriteText(out / f, "previous run\n");
  }
  manifold::testing::WriteText(out / "notes.txt", "the operator's\n");
  const std::vector<std::string> args{"mission", "--server", "127.0.0.1:1", "--startup-timeout",
                                      "0.5", "--web", "off", "--out", out.string()};
  EXPECT_EQ(Wait(Spawn(args, dir_, "keep"), 10s), 1);  // session.log exists: refused
  EXPECT_TRUE(fs::exists(out / "trajectories" / "Old.tum"));
  EXPECT_EQ(manifold::testing::ReadText(out / "session.log"), "previous run\n");
  std::vector<std::string> forced = args;
  forced.push_back("--force");
  EXPECT_EQ(Wait(Spawn(forced, dir_, "force"), 10s), 1);  // no server to map
  const std::string said = manifold::testing::ReadText(dir_ / "force.out") +
                           manifold::testing::ReadText(dir_ / "force.err");
  EXPECT_NE(said.find("3 files removed"), std::string::npos) << said;
  EXPECT_FALSE(fs::exists(out / "trajectories" / "Old.tum"));
  EXPECT_FALSE(fs::exists(out / "map.png"));
  EXPECT_FALSE(fs::exists(out / "summary.yaml"));
  EXPECT_EQ(manifold::testing::ReadText(out / "session.log").rfind("# manifold-session 1", 0), 0u);
  EXPECT_EQ(manifold::testing::ReadText(out / "notes.txt"), "the operator's\n");
}

TEST_F(MissionCli, HelpNamesEveryOption) {
  const pid_t help = Spawn({"mission", "--help"}, dir_, "help");
  EXPECT_EQ(Wait(help, 10s), 0);
  const std::string text = manifold::testing::ReadText(dir_ / "help.out");
  for (const char* o : {"--config", "--server", "--robots", "--out", "--duration", "--web",
                        "--web-token", "--force", "trajectories/*.tum", "SIGTERM"}) {
    EXPECT_NE(text.find(o), std::string::npos) << o;
  }
}

}  // namespace

// The live-mission tests' simulator: manifold's own server on the testroom world in this
// process (loopback, a free port), serving from a thread until Stop(), which writes the truth.
#pragma once

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "config/mission_config.h"
#include "config/world_config.h"
#include "sim/server/host_impl.h"
#include "sim/server/server.h"
#include "sim/truth_files.h"
#include "station/mission.h"

namespace manifold::testing {

inline std::string Testroom() {
  return std::string(MANIFOLD_SOURCE_DIR) + "/maps/testroom/world.yaml";
}

// A mission of `robots` robots against the simulator on `port`, for `duration_s` sim seconds,
// outputs in `out` (autosaves every 10 s, status every 1 s); the tests change what they need.
inline station::MissionOptions TestMission(std::uint16_t port, const std::filesystem::path& out,
                                           int robots, double duration_s) {
  station::MissionOptions o;
  o.config = config::DefaultMissionConfig();
  o.config.port = port;
  o.config.robot_count = robots;
  o.config.duration_s = duration_s;
  o.config.autosave_period_s = 10.0;
  o.config.status_period_s = 1.0;
  o.out_dir = out.string();
  o.startup_timeout_s = 20.0;
  return o;
}

// Collects a mission's status lines (its sink is called from the control thread; Get() from any).
struct StatusLines {
  std::mutex mu;
  std::string text;
  std::function<void(const std::string&)> Sink() {
    return [this](const std::string& l) {
      std::lock_guard lock(mu);
      text += l + "\n";
    };
  }
  std::string Get() {
    std::lock_guard lock(mu);
    return text;
  }
};

// A loopback port nothing listens on right now.
inline std::uint16_t FreePort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  EXPECT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  socklen_t len = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  ::close(fd);
  return ntohs(a.sin_port);
}

// How many times slower than a test asks the simulator runs: MANIFOLD_TEST_SLOWDOWN (>= 1,
// default 1). scripts/tsan.sh sets it: ThreadSanitizer slows every thread several times, and a
// live mission's accuracy depends on its SLAM threads keeping up with the simulator's clock.
inline double TestSlowdown() {
  const char* v = std::getenv("MANIFOLD_TEST_SLOWDOWN");
  const double f = v != nullptr ? std::atof(v) : 1.0;
  return f >= 1.0 ? f : 1.0;
}

// The simulator on the testroom (or `world`), serving from a thread until Stop() (which writes
// the truth). `time_scale`: simulated seconds per wall second, divided by TestSlowdown();
// `tweak` changes the world's simulator options (e.g. server.spawn_delay_s).
class Simulator {
 public:
  Simulator(double time_scale, const std::string& truth_dir, std::uint16_t port = 0,
            const std::string& world_file = Testroom(),
            const std::function<void(sim::SimOptions&)>& tweak = {}) {
    sim::SimOptions sim_options;
    auto world = config::LoadWorld(world_file, &sim_options);
    EXPECT_TRUE(world.ok());
    if (tweak) tweak(sim_options);
    sim::server::ServerOptions o;
    o.port = port;
    o.time_scale = time_scale / TestSlowdown();
    o.physics_step_s = sim_options.physics_step_s;
    o.write_truth = [truth_dir](const sim::Truth& t) { return sim::WriteTruthFiles(truth_dir, t); };
    server_ = std::make_unique<sim::server::Server>(
        std::make_unique<sim::server::SimHost>(std::move(*world), sim_options, 3), o);
    EXPECT_TRUE(server_->Listen().ok());
    thread_ = std::thread([this] { result_ = server_->Run(); });
  }
  ~Simulator() { Stop(); }
  void Stop() {
    if (thread_.joinable()) {
      server_->Stop();
      thread_.join();
    }
  }
  std::uint16_t port() const { return server_->port(); }
  sim::server::Server& server() { return *server_; }

 private:
  std::unique_ptr<sim::server::Server> server_;
  std::thread thread_;
  Status result_ = OkStatus();
};

}  // namespace manifold::testing

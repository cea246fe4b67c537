// Runs a simulator Server in-process on an ephemeral loopback port, in a background thread,
// over the testroom world (maps/testroom/world.yaml). Stop() joins; the destructor stops too.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <thread>

#include "config/world_config.h"
#include "sim/server/host_impl.h"
#include "sim/server/server.h"

namespace manifold::sim::server::testing {

inline std::string TestroomPath() {
  return std::string(MANIFOLD_SOURCE_DIR) + "/maps/testroom/world.yaml";
}

// The testroom world with its sim options; fails the test when it cannot be loaded.
inline World LoadTestroom(SimOptions* options) {
  auto world = config::LoadWorld(TestroomPath(), options);
  EXPECT_TRUE(world.ok()) << (world.ok() ? "" : world.error().Message());
  return world.ok() ? std::move(*world) : World{};
}

class RunningServer {
 public:
  explicit RunningServer(ServerOptions options, std::uint64_t seed = 7) {
    SimOptions sim_options;
    world_ = LoadTestroom(&sim_options);
    options.port = 0;
    options.physics_step_s = sim_options.physics_step_s;
    server_ =
        std::make_unique<Server>(std::make_unique<SimHost>(world_, sim_options, seed), options);
    const Status listening = server_->Listen();
    EXPECT_TRUE(listening.ok()) << (listening.ok() ? "" : listening.error().Message());
    thread_ = std::thread([this] { result_ = server_->Run(); });
  }
  ~RunningServer() { static_cast<void>(Stop()); }

  Status Stop() {
    if (thread_.joinable()) {
      server_->Stop();
      thread_.join();
    }
    return result_;
  }
  std::uint16_t port() const { return server_->port(); }
  Server& server() { return *server_; }
  const World& world() const { return world_; }

 private:
  World world_;
  std::unique_ptr<Server> server_;
  std::thread thread_;
  Status result_ = OkStatus();
};

// Fast options for tests: time-scale 20 keeps each test well under a few seconds.
inline ServerOptions FastOptions() {
  ServerOptions options;
  options.port = 0;
  options.time_scale = 20.0;
  return options;
}

}  // namespace manifold::sim::server::testing

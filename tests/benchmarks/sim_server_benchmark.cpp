// How many robots one core can serve: the CPU cost of one simulated second for N robots on the
// large world (maps/large), i.e. stepping the simulation in 0.01 s physics steps and encoding
// every sensor line (laser 5 Hz, STA/odometry/INS/ground truth 10 Hz, RFID/victims 2 Hz) as the
// server does. robots_per_core = 1 / (cost per robot per sim second x time-scale 4).
//   build-*/benchmarks/sim_server_benchmark
#include <benchmark/benchmark.h>
#include <spdlog/spdlog.h>

#include <filesystem>
#include <memory>
#include <string>

#include "config/world_config.h"
#include "sim/server/host_impl.h"

namespace {

using manifold::sim::SimOptions;
using manifold::sim::World;
using manifold::sim::server::ClientOutput;
using manifold::sim::server::SimHost;

constexpr double kTimeScale = 4.0;

std::string LargeWorldPath() { return std::string(MANIFOLD_SOURCE_DIR) + "/maps/large/world.yaml"; }

// Spawns n robots: at the start poses first, then on a lattice of free spots. Returns the
// number spawned.
int SpawnRobots(SimHost& host, const World& world, int n) {
  int spawned = 0;
  auto try_spawn = [&](const std::string& init) {
    std::string reply;
    const std::size_t before = host.robot_count();
    host.Connect(static_cast<unsigned>(spawned + 1));
    host.HandleLine(static_cast<unsigned>(spawned + 1), init, &reply);
    if (host.robot_count() > before) {
      // Drive a gentle arc so the robots move, turn and meet walls.
      host.HandleLine(static_cast<unsigned>(spawned + 1),
                      spawned % 2 ? "DRIVE {Left 3} {Right 4}" : "DRIVE {Left 4} {Right 3}",
                      &reply);
      ++spawned;
    }
  };
  for (const auto& start : world.start_poses) {
    if (spawned >= n) break;
    try_spawn("INIT {ClassName USARBot.P2AT} {Name R" + std::to_string(spawned) + "} {Start " +
              start.tag + "}");
  }
  const auto& map = world.map;
  for (double y = map.origin().y + 1.0; y < map.origin().y + map.height_m() && spawned < n;
       y += 1.3) {
    for (double x = map.origin().x + 1.0; x < map.origin().x + map.width_m() && spawned < n;
         x += 1.3) {
      if (map.DiscCollides({x, y}, 0.4)) continue;
      // Wire frame: y right (negated).
      try_spawn("INIT {ClassName USARBot.P2AT} {Name R" + std::to_string(spawned) + "} {Location " +
                std::to_string(x) + "," + std::to_string(-y) + ",0}");
    }
  }
  return spawned;
}

void BM_StepAndEncodeOneSimSecond(benchmark::State& state) {
  if (!std::filesystem::exists(LargeWorldPath())) {
    state.SkipWithError(("no " + LargeWorldPath()).c_str());
    return;
  }
  SimOptions options;
  auto world = manifold::config::LoadWorld(LargeWorldPath(), &options);
  if (!world.ok()) {
    state.SkipWithError(world.error().Message().c_str());
    return;
  }
  spdlog::set_level(spdlog::level::warn);  // no "spawned" lines in the table
  const int wanted = static_cast<int>(state.range(0));
  SimHost host(*world, options, 42);
  const int robots = SpawnRobots(host, *world, wanted);
  if (robots < wanted) {
    state.SkipWithError("not enough free space for the robots");
    return;
  }
  const int steps = static_cast<int>(1.0 / options.physics_step_s + 0.5);
  std::vector<ClientOutput> outputs;
  std::size_t bytes = 0;
  for (auto _ : state) {
    for (int i = 0; i < steps; ++i) {
      host.Step(options.physics_step_s, &outputs);
      for (const auto& o : outputs) bytes += o.bytes.size();
      outputs.clear();
    }
  }
  // Each iteration is one sim second for `robots` robots.
  state.counters["robots_per_core"] =
      benchmark::Counter(robots / kTimeScale, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["ms_per_robot_sim_s"] = benchmark::Counter(
      robots / 1e3, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["wire_bytes_per_robot_sim_s"] =
      static_cast<double>(bytes) / static_cast<double>(state.iterations()) / robots;
}
BENCHMARK(BM_StepAndEncodeOneSimSecond)->Arg(1)->Arg(8)->Arg(32)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

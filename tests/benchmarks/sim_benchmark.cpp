// Simulator core throughput on the large world (maps/large): laser scans per second, and how
// many simulated seconds per wall second a 32-robot team with every default sensor costs.
// Run: build/benchmarks/sim_benchmark
#include <benchmark/benchmark.h>

#include <string>

#include "config/world_config.h"
#include "sim/rng.h"
#include "sim/simulation.h"

namespace manifold::sim {
namespace {

// Spawns n robots: at the start poses first, then at seeded random free places.
std::vector<RobotHandle> SpawnTeam(Simulation& sim, int n) {
  std::vector<RobotHandle> out;
  for (const StartPose& s : sim.world().start_poses) {
    if (static_cast<int>(out.size()) == n) break;
    if (auto h = sim.Spawn(s.tag, s.pose)) out.push_back(*h);
  }
  Rng rng(5);
  const OccupancyMap& m = sim.world().map;
  for (int tries = 0; static_cast<int>(out.size()) < n && tries < 100000; ++tries) {
    const double x = m.origin().x + m.width_m() * rng.Uniform();
    const double y = m.origin().y + m.height_m() * rng.Uniform();
    const std::string n = std::to_string(out.size());
    if (auto h = sim.Spawn("R" + n, geometry::SE2(x, y, rng.Uniform() * 6.28))) {
      out.push_back(*h);
    }
  }
  for (RobotHandle h : out) (void)sim.Drive(h, 60, 70, true);
  return out;
}

World LargeWorld(benchmark::State& state) {
  auto w = config::LoadWorld(std::string(MANIFOLD_SOURCE_DIR) + "/maps/large/world.yaml");
  if (!w) state.SkipWithError(w.error().Message().c_str());
  return w ? std::move(*w) : World{};
}

// One physics step with every robot scanning: items = scans.
void BM_LaserScans(benchmark::State& state) {
  SimOptions o;
  o.status.rate_hz = o.odometry.rate_hz = o.ins.rate_hz = o.ground_truth.rate_hz = 0.0;
  o.rfid.rate_hz = o.victim.rate_hz = 0.0;
  o.laser.rate_hz = 1.0 / o.physics_step_s;
  Simulation sim(LargeWorld(state), o, 1);
  const auto team = SpawnTeam(sim, static_cast<int>(state.range(0)));
  std::vector<SensorEvent> events;
  std::size_t scans = 0;
  for (auto _ : state) {
    events.clear();
    sim.Step(o.physics_step_s, &events);
    scans += events.size();
    benchmark::DoNotOptimize(events.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(scans));
  state.counters["robots"] = static_cast<double>(team.size());
}
BENCHMARK(BM_LaserScans)->Arg(8)->Arg(32)->Unit(benchmark::kMicrosecond);

// 0.05 s of simulation with default sensors; sim_s_per_s is the reachable time scale.
void BM_TeamSecond(benchmark::State& state) {
  SimOptions o;
  Simulation sim(LargeWorld(state), o, 1);
  const auto team = SpawnTeam(sim, static_cast<int>(state.range(0)));
  std::vector<SensorEvent> events;
  for (auto _ : state) {
    events.clear();
    sim.Step(0.05, &events);
    benchmark::DoNotOptimize(events.data());
  }
  state.counters["sim_s_per_s"] = benchmark::Counter(0.05 * static_cast<double>(state.iterations()),
                                                     benchmark::Counter::kIsRate);
  state.counters["robots"] = static_cast<double>(team.size());
}
BENCHMARK(BM_TeamSecond)->Arg(32)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace manifold::sim

BENCHMARK_MAIN();

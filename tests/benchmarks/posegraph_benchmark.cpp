// Pose-graph optimisation on the standard 2D datasets (Intel, MIT Killian "MITb", Manhattan3500
// "M3500b"; Carlone's collection, see /work/shared/datasets/README.md): final chi^2 and time,
// from the files' initial guesses and from the linear initialisation.
//   build/benchmarks/posegraph_benchmark
#include <benchmark/benchmark.h>

#include <string>

#include "io/g2o.h"
#include "optimization/pose_graph_optimizer.h"

namespace manifold::optimization {
namespace {

void BM_Optimize(benchmark::State& state, const std::string& file, Initialization init) {
  const std::string path = std::string(MANIFOLD_DATASETS_DIR) + "/posegraphs/" + file;
  const auto graph = io::ReadG2o(path);
  if (!graph.ok()) {
    state.SkipWithError(graph.error().Message().c_str());
    return;
  }
  OptimizerOptions options;
  options.initialization = init;
  OptimizerSummary summary;
  for (auto _ : state) {
    const auto result = OptimizePoseGraph(*graph, options);
    if (!result.ok()) {
      state.SkipWithError(result.error().Message().c_str());
      return;
    }
    summary = result->summary;
    benchmark::DoNotOptimize(result->poses.data());
  }
  state.counters["chi2_initial"] = summary.chi2_initial;
  state.counters["chi2_init"] = summary.chi2_initialized;
  state.counters["chi2_final"] = summary.chi2_final;
  state.counters["ceres_cost_x2"] = 2 * summary.ceres_final_cost;  // = chi2_final
  state.counters["iterations"] = summary.iterations;
  state.counters["usable"] = summary.usable ? 1 : 0;
}

#define MANIFOLD_POSEGRAPH_BENCHMARK(name, file)                                    \
  BENCHMARK_CAPTURE(BM_Optimize, name##_from_file, file, Initialization::kNone)     \
      ->Unit(benchmark::kMillisecond)                                               \
      ->Iterations(1);                                                              \
  BENCHMARK_CAPTURE(BM_Optimize, name##_linear_init, file, Initialization::kLinear) \
      ->Unit(benchmark::kMillisecond)                                               \
      ->MinTime(1.0)

MANIFOLD_POSEGRAPH_BENCHMARK(Intel, "input_INTEL_g2o.g2o");
MANIFOLD_POSEGRAPH_BENCHMARK(MITb, "input_MITb_g2o.g2o");
MANIFOLD_POSEGRAPH_BENCHMARK(M3500b, "input_M3500b_g2o.g2o");

}  // namespace
}  // namespace manifold::optimization

BENCHMARK_MAIN();

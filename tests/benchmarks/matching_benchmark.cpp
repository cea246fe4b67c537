// Weighted Scan Matcher speed: median time per match on consecutive pairs of real scans (MIT
// CSAIL, 361 beams, and the same decimated to 181; Intel corrected log, 180 beams) and on
// synthetic scans. Also a replay of all consecutive MIT CSAIL pairs with odometry as initial
// guess, whose counters report the fraction converged/ok (and ok after the correlative
// fallback) and the error against mit-csail.relations where a relation links the two scans.
// Run: matching_benchmark --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "matching/correlative_matcher.h"
#include "matching/weighted_scan_matcher.h"
#include "support/synthetic_world.h"

namespace {

using manifold::geometry::SE2;
using manifold::matching::MatchResult;
using manifold::matching::PreparedScan;
using manifold::matching::WeightedScanMatcher;
using manifold::scan::LaserScan;

struct LogScan {
  LaserScan scan;
  SE2 odom;
  double ipc_timestamp_s = 0.0;
};

// Tiny FLASER reader (the io CARMEN reader lives elsewhere): n r1..rn x y th ox oy oth ipc ...
bool ParseFlaser(const std::string& line, LogScan& out) {
  std::istringstream in(line);
  std::string tag;
  int n = 0;
  if (!(in >> tag >> n) || tag != "FLASER" || n <= 0) return false;
  out.scan.ranges_m.resize(n);
  for (float& r : out.scan.ranges_m) in >> r;
  double x, y, th, ox, oy, oth, ipc;
  if (!(in >> x >> y >> th >> ox >> oy >> oth >> ipc)) return false;
  out.odom = SE2(ox, oy, oth);
  out.ipc_timestamp_s = ipc;
  out.scan.timestamp_s = ipc;
  const double step = (n == 180 || n == 181) ? 1.0 : (n == 360 || n == 361) ? 0.5 : 180.0 / (n - 1);
  out.scan.angle_min_rad = -0.5 * std::numbers::pi;
  out.scan.angle_increment_rad = step * std::numbers::pi / 180.0;
  out.scan.range_min_m = 0.01;
  out.scan.range_max_m = 81.91;  // 81.91 means "no return"; the filter drops it
  return true;
}

std::vector<LogScan> ReadLog(const std::string& path) {
  std::vector<LogScan> scans;
  gzFile f = gzopen(path.c_str(), "rb");  // reads plain files too
  if (f == nullptr) return scans;
  std::string line;
  char buf[65536];
  while (gzgets(f, buf, sizeof(buf)) != nullptr) {
    line.assign(buf);
    LogScan s;
    if (line.rfind("FLASER", 0) == 0 && ParseFlaser(line, s)) scans.push_back(std::move(s));
  }
  gzclose(f);
  return scans;
}

const std::vector<LogScan>& MitScans() {
  static const std::vector<LogScan> scans =
      ReadLog(std::string(MANIFOLD_DATASETS_DIR) + "/mit-csail/mit-csail.clf");
  return scans;
}

LaserScan Decimate(const LaserScan& s) {
  LaserScan d = s;
  d.ranges_m.clear();
  for (std::size_t i = 0; i < s.ranges_m.size(); i += 2) d.ranges_m.push_back(s.ranges_m[i]);
  d.angle_increment_rad = 2.0 * s.angle_increment_rad;
  return d;
}

struct PairSet {
  std::vector<PreparedScan> refs;
  std::vector<LaserScan> curs;
  std::vector<SE2> guesses;
};

// Consecutive pairs with the odometry difference as guess; references prepared once.
PairSet MakePairs(const std::vector<LogScan>& scans, bool decimate) {
  const WeightedScanMatcher matcher;
  PairSet set;
  for (std::size_t k = 0; k < scans.size(); ++k) {
    set.curs.push_back(decimate ? Decimate(scans[k].scan) : scans[k].scan);
    set.refs.push_back(matcher.Prepare(set.curs.back()));
    if (k + 1 < scans.size()) {
      set.guesses.push_back(manifold::geometry::Between(scans[k].odom, scans[k + 1].odom));
    }
  }
  return set;
}

// Times Match(prepared reference, raw current scan): the current's preparation is included.
void RunPairs(benchmark::State& state, const PairSet& set) {
  if (set.curs.size() < 2) {
    state.SkipWithError("dataset absent (MANIFOLD_DATASETS_DIR)");
    return;
  }
  const WeightedScanMatcher matcher;
  std::size_t i = 0, ok = 0, runs = 0;
  for (auto _ : state) {
    const std::size_t k = i % set.guesses.size();
    const MatchResult r = matcher.Match(set.refs[k], set.curs[k + 1], set.guesses[k]);
    benchmark::DoNotOptimize(r);
    ok += r.ok();
    ++runs;
    ++i;
  }
  state.counters["beams"] = static_cast<double>(set.curs[0].ranges_m.size());
  state.counters["ok_fraction"] = runs ? static_cast<double>(ok) / runs : 0.0;
}

void BM_MitCsail361(benchmark::State& state) {
  static const PairSet set = MakePairs(MitScans(), false);
  RunPairs(state, set);
}
void BM_MitCsail181(benchmark::State& state) {
  static const PairSet set = MakePairs(MitScans(), true);
  RunPairs(state, set);
}
void BM_Intel180(benchmark::State& state) {
  static const PairSet set = MakePairs(
      ReadLog(std::string(MANIFOLD_DATASETS_DIR) + "/intel/intel-corrected.log.gz"), false);
  RunPairs(state, set);
}

void BM_Synthetic(benchmark::State& state) {
  namespace t = manifold::testing;
  t::LaserSpec spec;
  spec.beams = static_cast<int>(state.range(0));
  const SE2 truth(0.2, -0.1, 0.08);
  const LaserScan ref = t::Cast(t::RoomWithBoxes(), SE2(0.3, 0.2, 0.4), spec, 1);
  const LaserScan cur = t::Cast(t::RoomWithBoxes(), SE2(0.3, 0.2, 0.4) * truth, spec, 2);
  const WeightedScanMatcher matcher;
  const PreparedScan prepared = matcher.Prepare(ref);
  for (auto _ : state) {
    benchmark::DoNotOptimize(matcher.Match(prepared, cur, truth * SE2(0.1, 0.1, 0.05)));
  }
}

// Preparing one real scan (normals, covariances, beam table): part of every Match(ref, raw).
void BM_PrepareMitCsail361(benchmark::State& state) {
  const std::vector<LogScan>& scans = MitScans();
  if (scans.empty()) {
    state.SkipWithError("dataset absent (MANIFOLD_DATASETS_DIR)");
    return;
  }
  const WeightedScanMatcher matcher;
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(matcher.Prepare(scans[i++ % scans.size()].scan));
}

// The coarse correlative search + WSM refinement, from a 0.5 m / 25 degree guess error.
void BM_CorrelativeSynthetic361(benchmark::State& state) {
  namespace t = manifold::testing;
  const SE2 truth(0.2, -0.1, 0.08);
  const WeightedScanMatcher wsm;
  const PreparedScan ref = wsm.Prepare(t::Cast(t::RoomWithBoxes(), SE2(0.3, 0.2, 0.4), {}, 1));
  const PreparedScan cur =
      wsm.Prepare(t::Cast(t::RoomWithBoxes(), SE2(0.3, 0.2, 0.4) * truth, {}, 2));
  const manifold::matching::CorrelativeMatcher matcher;
  for (auto _ : state) {
    benchmark::DoNotOptimize(matcher.Match(ref, cur, truth * SE2(0.4, -0.3, 0.44)));
  }
}

// Relations "t1 t2 x y z roll pitch yaw": pose at t2 in the frame of t1 (ground truth).
std::map<std::pair<long long, long long>, SE2> ReadRelations(const std::string& path) {
  std::map<std::pair<long long, long long>, SE2> rel;
  std::ifstream in(path);
  double t1, t2, x, y, z, roll, pitch, yaw;
  while (in >> t1 >> t2 >> x >> y >> z >> roll >> pitch >> yaw) {
    rel[{std::llround(t1 * 1000.0), std::llround(t2 * 1000.0)}] = SE2(x, y, yaw);
  }
  return rel;
}

// Accuracy replay: every consecutive MIT CSAIL pair, odometry as guess, Prepare included.
void BM_MitCsailReplayAccuracy(benchmark::State& state) {
  const std::vector<LogScan>& scans = MitScans();
  if (scans.size() < 2) {
    state.SkipWithError("dataset absent (MANIFOLD_DATASETS_DIR)");
    return;
  }
  const auto relations =
      ReadRelations(std::string(MANIFOLD_DATASETS_DIR) + "/mit-csail/mit-csail.relations");
  const WeightedScanMatcher matcher;
  const manifold::matching::CorrelativeMatcher fallback;
  double rescued = 0;
  double ok = 0, converged = 0, degenerate = 0, checked = 0, within = 0;
  std::vector<double> err_m, err_deg, err_m_strong, err_deg_strong;
  for (auto _ : state) {
    ok = converged = degenerate = checked = within = rescued = 0;
    err_m.clear(), err_deg.clear(), err_m_strong.clear(), err_deg_strong.clear();
    PreparedScan ref = matcher.Prepare(scans[0].scan);
    for (std::size_t k = 0; k + 1 < scans.size(); ++k) {
      PreparedScan cur = matcher.Prepare(scans[k + 1].scan);
      const SE2 guess = manifold::geometry::Between(scans[k].odom, scans[k + 1].odom);
      MatchResult r = matcher.Match(ref, cur, guess);
      ok += r.ok();
      converged += r.quality.converged;
      if (!r.ok()) {  // the coarse search as a fallback
        r = fallback.Match(ref, cur, guess);
        rescued += r.ok();
      }
      degenerate += r.ok() && r.degenerate();
      const auto it = relations.find({std::llround(scans[k].ipc_timestamp_s * 1000.0),
                                      std::llround(scans[k + 1].ipc_timestamp_s * 1000.0)});
      if (r.ok() && it != relations.end()) {
        const SE2 e = manifold::geometry::Between(it->second, r.reference_T_current);
        err_m.push_back(e.translation().Norm());
        err_deg.push_back(std::abs(e.theta()) * 180.0 / std::numbers::pi);
        within += err_m.back() < 0.05 && err_deg.back() < 1.0;
        if (!r.degenerate()) {
          err_m_strong.push_back(err_m.back());
          err_deg_strong.push_back(err_deg.back());
        }
        ++checked;
      }
      ref = std::move(cur);
    }
  }
  const double pairs = static_cast<double>(scans.size() - 1);
  auto median = [](std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  state.counters["pairs"] = pairs;
  state.counters["ok_fraction"] = ok / pairs;
  state.counters["converged_fraction"] = converged / pairs;
  state.counters["ok_with_fallback_fraction"] = (ok + rescued) / pairs;
  state.counters["degenerate_fraction"] = degenerate / pairs;
  state.counters["with_relation"] = checked;
  state.counters["within_5cm_1deg"] = checked > 0 ? within / checked : 0.0;
  state.counters["median_err_m"] = median(err_m);
  state.counters["median_err_deg"] = median(err_deg);
  state.counters["median_err_m_not_degenerate"] = median(err_m_strong);
  state.counters["median_err_deg_not_degenerate"] = median(err_deg_strong);
}

BENCHMARK(BM_MitCsail361)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MitCsail181)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Intel180)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PrepareMitCsail361)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Synthetic)->Arg(181)->Arg(361)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CorrelativeSynthetic361)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MitCsailReplayAccuracy)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

// What the operator's web view costs (issue 16: "32 robots with two viewers open must not raise
// the SLAM lag or drop scans"). Views of the fake station's scripted mission with 32 robots whose
// trails hold 1500 poses (300 s at 5 Hz); the map is the large world's own image (maps/large,
// 1620 x 1220 cells of 0.05 m), as if the live map covered all of it.
//   station side: copying a View, MapImageFromGrid, Server::Publish (what a station thread pays)
//   server side:  EncodeView, EncodeMapPng (the encoder thread)
//   end to end:   a server, two viewers of the tests' own client reading everything, 2 Hz for
//                 10 s, the map changing every 2 s: bytes per second per viewer, the server's
//                 CPU (process CPU minus the viewers' and the publisher's threads)
//   build/benchmarks/web_benchmark
#include <benchmark/benchmark.h>
#include <spdlog/spdlog.h>
#include <sys/resource.h>
#include <time.h>

#include <atomic>
#include <chrono>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "fake_station.h"
#include "web/png.h"
#include "web/server.h"
#include "web/view_json.h"
#include "ws_client.h"

namespace manifold::web {
namespace {

constexpr int kRobots = 32;
constexpr std::size_t kTrailPoints = 1500;

testing::ScriptOptions Script() {
  testing::ScriptOptions o;
  o.robots = kRobots;
  o.trail_points = kTrailPoints;
  o.room_width_m = 80.0;  // the large world's extent
  o.room_height_m = 60.0;
  o.scan_beams = 181;
  return o;
}

// maps/large/map.pgm as cells: black walls, white free, grey unknown; PGM row 0 is the top.
std::shared_ptr<const MapImage> LargeWorldMap(std::uint64_t revision) {
  static const cv::Mat pgm =
      cv::imread(std::string(MANIFOLD_SOURCE_DIR) + "/maps/large/map.pgm", cv::IMREAD_GRAYSCALE);
  auto map = std::make_shared<MapImage>();
  map->revision = revision;
  map->resolution_m = 0.05;
  map->width = pgm.cols;
  map->height = pgm.rows;
  map->cells.resize(static_cast<std::size_t>(pgm.cols) * pgm.rows);
  for (int r = 0; r < pgm.rows; ++r) {
    for (int x = 0; x < pgm.cols; ++x) {
      const std::uint8_t v = pgm.at<std::uint8_t>(r, x);
      map->cells[static_cast<std::size_t>(pgm.rows - 1 - r) * pgm.cols + x] = v < 100 ? kMapOccupied
                                                                              : v > 250
                                                                                  ? kMapFree
                                                                                  : kMapUnknown;
    }
  }
  return map;
}

grid::OccupancyGrid LargeWorldGrid() {
  const auto map = LargeWorldMap(1);
  grid::OccupancyGrid grid(grid::GridOptions{}, {0.0, 0.0}, map->width, map->height);
  for (int y = 0; y < map->height; ++y) {
    for (int x = 0; x < map->width; ++x) {
      const std::uint8_t c = map->cells[static_cast<std::size_t>(y) * map->width + x];
      if (c != kMapUnknown) grid.SetLogOdds({x, y}, c == kMapOccupied ? 3.0f : -2.0f);
    }
  }
  return grid;
}

const View& TheView() {
  static const View view = testing::ScriptedView(100, Script(), LargeWorldMap(1));
  return view;
}

double ThreadCpuS() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void BM_StationCopiesAView(benchmark::State& state) {
  for (auto _ : state) {
    View copy = TheView();
    benchmark::DoNotOptimize(copy.robots.data());
  }
}
BENCHMARK(BM_StationCopiesAView)->Unit(benchmark::kMicrosecond);

void BM_StationMapImageFromGrid(benchmark::State& state) {
  const grid::OccupancyGrid grid = LargeWorldGrid();
  for (auto _ : state) {
    MapImage image = MapImageFromGrid(grid, 1);
    benchmark::DoNotOptimize(image.cells.data());
  }
  state.counters["cells"] = static_cast<double>(grid.width()) * grid.height();
}
BENCHMARK(BM_StationMapImageFromGrid)->Unit(benchmark::kMillisecond);

// Only the Publish() call is timed, in the calling thread's CPU time (its wall time on a busy
// machine also holds the encoder's run when the wake-up hands it the core at once); the copy
// handed to it is made outside the timing.
void BM_StationPublishes(benchmark::State& state) {
  ServerOptions options;
  options.port = 0;
  options.port_fallback = false;
  Server server(options, {});
  if (!server.Start().ok()) return state.SkipWithError("no server");
  for (auto _ : state) {
    View copy = TheView();
    const double t0 = ThreadCpuS();
    server.Publish(std::move(copy));
    state.SetIterationTime(ThreadCpuS() - t0);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  server.Stop();
}
BENCHMARK(BM_StationPublishes)->UseManualTime()->Unit(benchmark::kMicrosecond)->Iterations(200);

void BM_ServerEncodesAView(benchmark::State& state) {
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string json = EncodeView(TheView(), 1, EncodeOptions{});
    bytes = json.size();
    benchmark::DoNotOptimize(json.data());
  }
  state.counters["view_kB"] = static_cast<double>(bytes) / 1e3;
}
BENCHMARK(BM_ServerEncodesAView)->Unit(benchmark::kMillisecond);

void BM_ServerEncodesTheMapPng(benchmark::State& state) {
  const auto map = LargeWorldMap(1);
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string png = EncodeMapPng(*map);
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["png_kB"] = static_cast<double>(bytes) / 1e3;
}
BENCHMARK(BM_ServerEncodesTheMapPng)->Unit(benchmark::kMillisecond);

double ProcessCpuS() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// A viewer reading everything until told to stop; its own CPU time and the bytes it read.
struct Reader {
  std::atomic<bool> stop{false};
  std::atomic<double> cpu_s{0.0};
  std::atomic<std::uint64_t> bytes{0}, views{0};
  std::thread thread;
  void Start(std::uint16_t port) {
    thread = std::thread([this, port] {
      testing::WsClient client;
      if (!client.Connect(port)) return;
      while (!stop) {
        auto m = client.Read(std::chrono::milliseconds(50));
        if (!m) continue;
        bytes += m->data.size();
        views += !m->binary && m->data.starts_with("{\"type\":\"view\"");
      }
      cpu_s = ThreadCpuS();
    });
  }
  void Join() {
    stop = true;
    thread.join();
  }
};

void BM_ServeTwoViewers(benchmark::State& state) {
  spdlog::set_level(spdlog::level::warn);
  constexpr double kSeconds = 10.0, kHz = 2.0;
  for (auto _ : state) {
    ServerOptions options;
    options.port = 0;
    options.port_fallback = false;
    Server server(options, {});
    if (!server.Start().ok()) return state.SkipWithError("no server");
    Reader readers[2];
    for (auto& r : readers) r.Start(server.port());
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const double cpu0 = ProcessCpuS(), main0 = ThreadCpuS();
    const auto t0 = std::chrono::steady_clock::now();
    double max_publish_s = 0.0, max_publish_cpu_s = 0.0;
    const int steps = static_cast<int>(kSeconds * kHz);
    for (int step = 0; step < steps; ++step) {
      // The map changes every 2 s (4 views), as a growing live map would.
      View view = testing::ScriptedView(100 + step, Script(), LargeWorldMap(1 + step / 4));
      const auto p0 = std::chrono::steady_clock::now();
      const double c0 = ThreadCpuS();
      server.Publish(std::move(view));
      max_publish_cpu_s = std::max(max_publish_cpu_s, ThreadCpuS() - c0);
      max_publish_s =
          std::max(max_publish_s,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - p0).count());
      std::this_thread::sleep_until(t0 + std::chrono::duration<double>((step + 1) / kHz));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the last view goes out
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double main_cpu = ThreadCpuS() - main0;  // making the views (the fake station's work)
    for (auto& r : readers) r.Join();
    const double server_cpu = ProcessCpuS() - cpu0 - main_cpu - readers[0].cpu_s - readers[1].cpu_s;
    const ServerStats stats = server.stats();
    server.Stop();
    state.counters["viewer_kB_per_s"] = static_cast<double>(readers[0].bytes) / wall / 1e3;
    state.counters["views_published"] = static_cast<double>(stats.views_published);
    state.counters["views_encoded"] = static_cast<double>(stats.views_encoded);
    state.counters["views_per_viewer"] = static_cast<double>(readers[0].views);
    state.counters["server_cpu_pct"] = 100.0 * server_cpu / wall;
    state.counters["encode_ms_mean"] =
        1e3 * stats.encode_s / std::max<double>(1, stats.views_encoded);
    state.counters["encode_ms_max"] = 1e3 * stats.max_encode_s;
    state.counters["png_ms_mean"] =
        1e3 * stats.map_encode_s / std::max<double>(1, stats.maps_encoded);
    state.counters["publish_wall_us_max"] = 1e6 * max_publish_s;
    state.counters["publish_cpu_us_max"] = 1e6 * max_publish_cpu_s;
    state.counters["dropped_viewers"] = static_cast<double>(stats.viewers_dropped);
  }
}
BENCHMARK(BM_ServeTwoViewers)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace manifold::web

BENCHMARK_MAIN();

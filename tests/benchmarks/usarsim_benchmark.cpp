// Throughput of the USARSim codec on the line that dominates the stream: a 181-beam laser.
#include <benchmark/benchmark.h>

#include <string>

#include "usarsim/framer.h"
#include "usarsim/laser.h"
#include "usarsim/messages.h"

namespace manifold::usarsim {
namespace {

RangeScannerReading Laser() {
  RangeScannerReading r{477.855, "Scanner1", 0.0174533, 3.14159, {}};
  for (int i = 0; i < 181; ++i) r.ranges_m.push_back(2.0 + 0.0137 * i);
  return r;
}

void BM_EncodeLaser(benchmark::State& state) {
  const RangeScannerReading r = Laser();
  for (auto _ : state) benchmark::DoNotOptimize(Encode(r));
}
BENCHMARK(BM_EncodeLaser);

void BM_DecodeLaser(benchmark::State& state) {
  const std::string line = Encode(Laser());
  for (auto _ : state) benchmark::DoNotOptimize(Decode(line));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * line.size()));
}
BENCHMARK(BM_DecodeLaser);

void BM_FrameDecodeToLaserScan(benchmark::State& state) {
  std::string stream;
  for (int i = 0; i < 100; ++i) stream += Encode(Laser());
  for (auto _ : state) {
    LineFramer f;
    f.Feed(stream, [](const FramedLine& l) {
      auto m = Decode(l.text);
      if (m) benchmark::DoNotOptimize(ToLaserScan(std::get<RangeScannerReading>(*m)));
    });
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * stream.size()));
}
BENCHMARK(BM_FrameDecodeToLaserScan);

void BM_DecodeSta(benchmark::State& state) {
  const std::string line =
      "STA {Time 477.7582} {Battery 99999} {Type GroundVehicle} {LightToggle False} "
      "{LightIntensity 100} {FrontSteer 0} {RearSteer 0}";
  for (auto _ : state) benchmark::DoNotOptimize(Decode(line));
}
BENCHMARK(BM_DecodeSta);

}  // namespace
}  // namespace manifold::usarsim

BENCHMARK_MAIN();

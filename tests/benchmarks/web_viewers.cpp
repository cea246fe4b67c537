// Viewers of a running station's operator page, for the mission bench (issue 16: "32 robots
// with two viewers open must not raise the SLAM lag or drop scans"): N clients of the tests' own
// WebSocket client on 127.0.0.1:PORT/ws, each selecting a robot as the page does (so the server
// also sends that robot's scans) and reading everything until the server closes or SECONDS pass.
// Prints per viewer: views, binary messages (map images), bytes, kB/s.
//   build/benchmarks/web_viewers PORT VIEWERS SECONDS [ROBOT]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "ws_client.h"

namespace {

using manifold::web::testing::WsClient;

struct Counts {
  bool connected = false;
  std::uint64_t views = 0, binary = 0, bytes = 0;
  double seconds = 0.0;
};

void Watch(std::uint16_t port, double seconds, const std::string& robot, Counts* out) {
  WsClient client;
  const auto t0 = std::chrono::steady_clock::now();
  const auto end = t0 + std::chrono::duration<double>(seconds);
  // The station may still be starting: try for a few seconds.
  while (!client.Connect(port) && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  out->connected = !client.closed() && client.handshake().status == 101;
  if (!out->connected) return;
  client.SendText("{\"type\":\"select\",\"robot\":\"" + robot + "\"}");
  while (std::chrono::steady_clock::now() < end && !client.closed()) {
    auto m = client.Read(std::chrono::milliseconds(100));
    if (!m) continue;
    out->bytes += m->data.size();
    out->binary += m->binary;
    out->views += !m->binary && m->data.starts_with("{\"type\":\"view\"");
  }
  out->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s PORT VIEWERS SECONDS [ROBOT]\n", argv[0]);
    return 2;
  }
  const auto port = static_cast<std::uint16_t>(std::atoi(argv[1]));
  const int viewers = std::atoi(argv[2]);
  const double seconds = std::atof(argv[3]);
  const std::string robot = argc > 4 ? argv[4] : "Robot1";
  std::vector<Counts> counts(static_cast<std::size_t>(viewers));
  std::vector<std::thread> threads;
  for (auto& c : counts) threads.emplace_back(Watch, port, seconds, robot, &c);
  for (auto& t : threads) t.join();
  int connected = 0;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const Counts& c = counts[i];
    connected += c.connected;
    std::printf("viewer %zu: %s, %llu views, %llu map images, %.0f kB, %.1f kB/s\n", i + 1,
                c.connected ? "connected" : "never connected",
                static_cast<unsigned long long>(c.views), static_cast<unsigned long long>(c.binary),
                c.bytes / 1e3, c.seconds > 0 ? c.bytes / 1e3 / c.seconds : 0.0);
  }
  return connected == viewers ? 0 : 1;
}

// web_fake_station: the web server fed by the fake station's scripted mission, to look at the
// page without a simulator (and for the browser test's manual twin). Not a test.
//   build/tests/web/web_fake_station [--port P] [--robots N] [--seconds S] [--hz H]
// Prints the operator URL; actions are printed as they arrive.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include "fake_station.h"
#include "web/server.h"

int main(int argc, char** argv) {
  using namespace manifold::web;
  ServerOptions options;
  testing::ScriptOptions script;
  double seconds = 60.0, hz = 2.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    const char* value = argv[i + 1];
    if (flag == "--port")
      options.port = static_cast<std::uint16_t>(std::atoi(value));
    else if (flag == "--robots")
      script.robots = std::atoi(value);
    else if (flag == "--seconds")
      seconds = std::atof(value);
    else if (flag == "--hz")
      hz = std::atof(value);
    else if (flag == "--token")
      options.token = value;
    else {
      std::fprintf(stderr, "unknown option %s\n", argv[i]);
      return 2;
    }
  }
  if (script.robots > 12) {
    script.room_width_m = 30.0;
    script.room_height_m = 20.0;
  }
  Server server(options, [](const Action& a) {
    std::printf("action: %s\n", FormatAction(a).c_str());
    std::fflush(stdout);
    return manifold::OkStatus();
  });
  if (auto st = server.Start(); !st) {
    std::fprintf(stderr, "%s\n", st.error().Message().c_str());
    return 1;
  }
  std::printf("%s\n", server.operator_url().c_str());
  std::fflush(stdout);
  const auto map = testing::RoomMap(1, script.room_width_m, script.room_height_m);
  const auto period = std::chrono::duration<double>(1.0 / hz);
  const int steps = static_cast<int>(seconds * hz);
  for (int step = 0; step < steps; ++step) {
    server.Publish(testing::ScriptedView(step, script, map));
    std::this_thread::sleep_for(period);
  }
  for (const auto& e : server.page_errors()) std::printf("page error: %s\n", e.c_str());
  server.Stop();
  return 0;
}

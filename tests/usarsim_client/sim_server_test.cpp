// The USARSim client connection against the real in-process `manifold sim` server over the
// testroom world (reusing the sim_server tests' fixture): banner, GETSTARTPOSES, INIT by tag,
// and laser lines that the codec decodes.
#include <gtest/gtest.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <string>
#include <variant>

#include "../sim_server/server_fixture.h"
#include "fake_server.h"
#include "usarsim/client/connection.h"
#include "usarsim/messages.h"

// ThreadSanitizer reads this when the test is built with -DMANIFOLD_SANITIZE=thread: config::LoadWorld
// reaches GDAL (uninstrumented, via OpenCV's image reader), whose two internal mutexes TSan sees
// taken in both orders on the main thread. That is GDAL's, not the connection's; nothing else.
extern "C" const char* __tsan_default_suppressions() { return "deadlock:libgdal.so\n"; }

namespace manifold::usarsim::client::testing {
namespace {

auto StartsWith(const std::string& prefix) {
  return [prefix](const std::string& line) { return line.rfind(prefix, 0) == 0; };
}

// Decodes `line` into message type T, failing the test otherwise.
template <typename T>
std::optional<T> DecodeAs(const std::string& line) {
  auto m = Decode(line);
  EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().Message()) << "\n" << line;
  if (!m.ok() || !std::holds_alternative<T>(*m)) return std::nullopt;
  return std::get<T>(*m);
}

TEST(ConnectionSimServerTest, SpawnsByTagAndDecodesStartPosesAndLaser) {
  // spdlog's registry is a function-local static in the uninstrumented libspdlog: made here,
  // before the server and client threads exist, so ThreadSanitizer sees it ordered.
  spdlog::default_logger();
  sim::server::testing::RunningServer server(sim::server::testing::FastOptions());
  Recorder recorder;
  ConnectionOptions options;
  options.port = server.port();
  options.label = "R1";
  Connection c(options, recorder.Callbacks());
  ASSERT_TRUE(c.Start().ok());

  const auto banner = recorder.WaitForLine(StartsWith("NFO {Gametype"));
  ASSERT_TRUE(banner.has_value());
  EXPECT_TRUE(DecodeAs<NfoBanner>(*banner).has_value());

  ASSERT_TRUE(c.Send(Encode(GetStartPoses{})).ok());
  const auto poses_line = recorder.WaitForLine(StartsWith("NFO {StartPoses"));
  ASSERT_TRUE(poses_line.has_value());
  const auto poses = DecodeAs<NfoStartPoses>(*poses_line);
  ASSERT_TRUE(poses.has_value());
  ASSERT_EQ(poses->poses.size(), server.world().start_poses.size());
  EXPECT_EQ(poses->poses.front().tag, "Start1");

  Init init;
  init.name = "R1";
  init.start = "Start1";
  ASSERT_TRUE(c.Send(Encode(init)).ok());
  const auto laser_line = recorder.WaitForLine([](const std::string& line) {
    return line.rfind("SEN ", 0) == 0 && line.find("{Type RangeScanner}") != std::string::npos;
  });
  ASSERT_TRUE(laser_line.has_value()) << "no SEN RangeScanner line";
  const auto laser = DecodeAs<RangeScannerReading>(*laser_line);
  ASSERT_TRUE(laser.has_value());
  ASSERT_FALSE(laser->ranges_m.empty());
  EXPECT_GT(laser->fov_rad, 0.0);
  const auto [lo, hi] = std::minmax_element(laser->ranges_m.begin(), laser->ranges_m.end());
  EXPECT_GT(*lo, 0.0);
  EXPECT_LE(*hi, 20.0 + 1e-3);  // the sim's max range (sim_options.h)
  EXPECT_EQ(c.counters().lines_too_long, 0u);
  c.Stop();
  EXPECT_EQ(c.state(), ConnectionState::kStopped);
}

}  // namespace
}  // namespace manifold::usarsim::client::testing

// The USARSim client connection against a fake plain-socket server on loopback (ephemeral
// ports). Every wait is bounded; each test ends by itself within a few seconds.
#include "usarsim/client/connection.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include "fake_server.h"

namespace manifold::usarsim::client::testing {
namespace {

using Clock = std::chrono::steady_clock;

ConnectionOptions OptionsFor(std::uint16_t port) {
  ConnectionOptions options;
  options.port = port;
  options.label = "test";
  options.initial_backoff_s = 0.05;
  options.max_backoff_s = 0.2;
  return options;
}

// Polls the connection's counters until pred holds (bounded).
template <typename Pred>
bool WaitCounters(const Connection& c, Pred pred, std::chrono::milliseconds timeout = 2000ms) {
  const auto end = Clock::now() + timeout;
  while (!pred(c.counters())) {
    if (Clock::now() > end) return false;
    std::this_thread::sleep_for(5ms);
  }
  return true;
}

TEST(ConnectionOptionsTest, ValidateNamesTheBadField) {
  ConnectionOptions options;
  EXPECT_TRUE(ValidateOptions(options).ok());
  options.connect_timeout_s = 0.0;
  ASSERT_FALSE(ValidateOptions(options).ok());
  EXPECT_NE(ValidateOptions(options).error().what.find("connect_timeout_s"), std::string::npos);
  options = ConnectionOptions{};
  options.max_backoff_s = 0.1;  // below the initial 0.2
  EXPECT_FALSE(ValidateOptions(options).ok());
  options = ConnectionOptions{};
  options.port = 0;
  EXPECT_FALSE(ValidateOptions(options).ok());
  Connection bad(options, {});
  EXPECT_FALSE(bad.Start().ok());
}

TEST(ConnectionOptionsTest, BackoffDoublesUpToTheMaximum) {
  ConnectionOptions options;  // 0.2 s doubling to 5 s
  const double expected[] = {0.2, 0.4, 0.8, 1.6, 3.2, 5.0, 5.0};
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(RetryDelayS(options, i + 1), expected[i], 1e-12) << i;
}

TEST(ConnectionTest, SendFramesLinesAndBoundsTheQueue) {
  ConnectionOptions options = OptionsFor(FreePort());
  options.max_queued_lines = 2;
  Connection c(options, {});  // never started: lines stay queued
  EXPECT_TRUE(c.Send("ABC").ok());
  EXPECT_TRUE(c.Send("DEF\n").ok());
  EXPECT_EQ(c.counters().send_queue_depth, 2u);
  EXPECT_EQ(c.counters().send_queue_bytes, 10u);  // both as "...\r\n"
  const Status full = c.Send("GHI\r\n");
  ASSERT_FALSE(full.ok());
  EXPECT_NE(full.error().what.find("queue full"), std::string::npos);
  EXPECT_EQ(c.counters().lines_dropped, 1u);
  EXPECT_FALSE(c.Send("INIT\nDRIVE").ok());  // would smuggle in a second command
  c.Stop();
  EXPECT_EQ(c.state(), ConnectionState::kStopped);
  EXPECT_FALSE(c.Send("ABC").ok());
}

TEST(ConnectionTest, ReceivesBannerAndLinesSplitAcrossSegments) {
  FakeServer server;
  ASSERT_TRUE(server.listening());
  Recorder recorder;
  Connection c(OptionsFor(server.port()), recorder.Callbacks());
  ASSERT_TRUE(c.Start().ok());
  ASSERT_TRUE(server.Accept());
  const std::string banner = "NFO {Gametype BotDeathMatch} {Level testroom} {TimeLimit 0}\r\n";
  const std::string parts[] = {banner, "SEN {Ti", "me 1.5} {Type Odometry}\r", "\nSTA {Time 2}\n"};
  std::size_t total = 0;
  for (const std::string& part : parts) {
    ASSERT_TRUE(server.SendRaw(part));
    total += part.size();
    std::this_thread::sleep_for(20ms);  // separate TCP segments
  }
  ASSERT_TRUE(recorder.WaitForLines(3));
  const std::vector<std::string> expected = {banner.substr(0, banner.size() - 2),
                                             "SEN {Time 1.5} {Type Odometry}", "STA {Time 2}"};
  EXPECT_EQ(recorder.lines(), expected);
  EXPECT_TRUE(WaitCounters(c, [&](const ConnectionCounters& k) {
    return k.lines_received == 3 && k.bytes_received == total;
  }));
  EXPECT_EQ(c.state(), ConnectionState::kConnected);
  const std::vector<ConnectionState> states = {ConnectionState::kConnecting,
                                               ConnectionState::kConnected};
  EXPECT_EQ(recorder.states(), states);
}

TEST(ConnectionTest, SendReachesTheServerWithCrLf) {
  FakeServer server;
  Recorder recorder;
  Connection c(OptionsFor(server.port()), recorder.Callbacks());
  ASSERT_TRUE(c.Send("GETSTARTPOSES").ok());  // queued before the connection is up
  ASSERT_TRUE(c.Start().ok());
  ASSERT_TRUE(server.Accept());
  ASSERT_TRUE(recorder.WaitForState(ConnectionState::kConnected));
  ASSERT_TRUE(c.Send("INIT {ClassName USARBot.P2AT} {Name R1} {Start Start1}\n").ok());
  ASSERT_TRUE(c.Send("DRIVE {Left 1} {Right 1}\r\n").ok());
  ASSERT_TRUE(server.ReadUntil("{Right 1}\r\n"));
  EXPECT_EQ(server.received(),
            "GETSTARTPOSES\r\nINIT {ClassName USARBot.P2AT} {Name R1} {Start Start1}\r\n"
            "DRIVE {Left 1} {Right 1}\r\n");
  EXPECT_TRUE(WaitCounters(c, [](const ConnectionCounters& k) {
    return k.lines_sent == 3 && k.send_queue_depth == 0 && k.bytes_sent == 97;
  }));
}

TEST(ConnectionTest, DiscardsAndCountsLinesTooLong) {
  FakeServer server;
  Recorder recorder;
  Connection c(OptionsFor(server.port()), recorder.Callbacks());
  ASSERT_TRUE(c.Start().ok());
  ASSERT_TRUE(server.Accept());
  ASSERT_TRUE(server.SendRaw(std::string(70 * 1024, 'x') + "\r\nSTA {Time 1}\r\n"));
  ASSERT_TRUE(recorder.WaitForLines(1));
  EXPECT_EQ(recorder.lines(), std::vector<std::string>{"STA {Time 1}"});
  EXPECT_EQ(c.counters().lines_too_long, 1u);
  EXPECT_EQ(c.counters().lines_received, 1u);
}

TEST(ConnectionTest, RetriesWithBackoffUntilTheServerAppears) {
  const std::uint16_t port = FreePort();
  Recorder recorder;
  Connection c(OptionsFor(port), recorder.Callbacks());
  ASSERT_TRUE(c.Start().ok());
  ASSERT_TRUE(WaitCounters(c, [](const ConnectionCounters& k) { return k.connect_attempts >= 3; }));
  EXPECT_EQ(c.state(), ConnectionState::kConnecting);
  FakeServer server(port);
  ASSERT_TRUE(server.listening()) << "port " << port << " was taken meanwhile";
  ASSERT_TRUE(server.Accept());
  ASSERT_TRUE(recorder.WaitForState(ConnectionState::kConnected));
  EXPECT_GE(c.counters().connect_attempts, 3u);
  EXPECT_TRUE(recorder.errors().empty());  // retries are logged, not errors
  ASSERT_TRUE(server.SendRaw("NFO {Gametype BotDeathMatch} {Level x} {TimeLimit 0}\r\n"));
  EXPECT_TRUE(recorder.WaitForLines(1));
}

TEST(ConnectionTest, ServerClosingMidSessionReportsDisconnected) {
  FakeServer server;
  Recorder recorder;
  Connection c(OptionsFor(server.port()), recorder.Callbacks());
  ASSERT_TRUE(c.Start().ok());
  ASSERT_TRUE(server.Accept());
  ASSERT_TRUE(server.SendRaw("STA {Time 1}\r\nSTA {Ti"));  // the partial line is dropped
  ASSERT_TRUE(recorder.WaitForLines(1));
  server.CloseClient();
  ASSERT_TRUE(recorder.WaitForState(ConnectionState::kDisconnected));
  EXPECT_EQ(c.state(), ConnectionState::kDisconnected);
  ASSERT_EQ(recorder.errors().size(), 1u);
  EXPECT_NE(recorder.errors()[0].what.find("closed"), std::string::npos);
  EXPECT_NE(recorder.errors()[0].where.find("test 127.0.0.1"), std::string::npos);
  EXPECT_EQ(c.last_error().what, recorder.errors()[0].what);
  EXPECT_FALSE(c.Send("DRIVE {Left 0} {Right 0}").ok());
  const auto start = Clock::now();
  c.Stop();
  c.Stop();  // idempotent
  EXPECT_LT(Clock::now() - start, 500ms);
  EXPECT_EQ(c.state(), ConnectionState::kDisconnected);  // the end reason stays
  EXPECT_EQ(recorder.lines(), std::vector<std::string>{"STA {Time 1}"});
}

TEST(ConnectionTest, StopDuringConnectRetryReturnsPromptly) {
  ConnectionOptions options = OptionsFor(FreePort());
  options.initial_backoff_s = 5.0;
  options.max_backoff_s = 5.0;
  Recorder recorder;
  Connection c(options, recorder.Callbacks());
  ASSERT_TRUE(c.Start().ok());
  ASSERT_TRUE(WaitCounters(c, [](const ConnectionCounters& k) { return k.connect_attempts >= 1; }));
  std::this_thread::sleep_for(50ms);  // now inside the 5 s backoff wait
  const auto start = Clock::now();
  c.Stop();
  EXPECT_LT(Clock::now() - start, 500ms);
  EXPECT_EQ(c.state(), ConnectionState::kStopped);
  EXPECT_EQ(recorder.states(), std::vector<ConnectionState>{ConnectionState::kConnecting});
  EXPECT_TRUE(recorder.errors().empty());
}

TEST(ConnectionTest, FailsAfterMaxAttempts) {
  ConnectionOptions options = OptionsFor(FreePort());
  options.initial_backoff_s = 0.01;
  options.max_backoff_s = 0.02;
  options.max_attempts = 3;
  Recorder recorder;
  Connection c(options, recorder.Callbacks());
  ASSERT_TRUE(c.Start().ok());
  ASSERT_TRUE(recorder.WaitForState(ConnectionState::kFailed));
  EXPECT_EQ(c.counters().connect_attempts, 3u);
  ASSERT_EQ(recorder.errors().size(), 1u);
  EXPECT_NE(recorder.errors()[0].what.find("after 3 attempt"), std::string::npos);
  const std::vector<ConnectionState> states = {ConnectionState::kConnecting,
                                               ConnectionState::kFailed};
  EXPECT_EQ(recorder.states(), states);
}

TEST(ConnectionTest, ConnectAttemptsTimeOut) {
  FakeServer server(0, /*backlog=*/0);  // never accepts
  Recorder filler_recorder;
  Connection filler(OptionsFor(server.port()), filler_recorder.Callbacks());
  ASSERT_TRUE(filler.Start().ok());
  ASSERT_TRUE(filler_recorder.WaitForState(ConnectionState::kConnected));  // queue now full
  ConnectionOptions options = OptionsFor(server.port());
  options.connect_timeout_s = 0.2;
  options.max_attempts = 2;
  Recorder recorder;
  Connection c(options, recorder.Callbacks());
  const auto start = Clock::now();
  ASSERT_TRUE(c.Start().ok());
  ASSERT_TRUE(recorder.WaitForState(ConnectionState::kFailed, 3000ms));
  EXPECT_GE(Clock::now() - start, 400ms);  // two attempts of 0.2 s
  ASSERT_EQ(recorder.errors().size(), 1u);
  EXPECT_NE(recorder.errors()[0].what.find("timed out"), std::string::npos)
      << recorder.errors()[0].what;
}

TEST(ConnectionTest, OverflowWithCloseEndsTheSession) {
  ConnectionOptions options = OptionsFor(FreePort());
  options.initial_backoff_s = 5.0;
  options.max_backoff_s = 5.0;
  options.max_queued_lines = 1;
  options.close_on_overflow = true;
  Recorder recorder;
  Connection c(options, recorder.Callbacks());
  ASSERT_TRUE(c.Start().ok());
  EXPECT_TRUE(c.Send("DRIVE {Left 1} {Right 1}").ok());
  EXPECT_FALSE(c.Send("DRIVE {Left 2} {Right 2}").ok());
  ASSERT_TRUE(recorder.WaitForState(ConnectionState::kDisconnected));
  ASSERT_EQ(recorder.errors().size(), 1u);
  EXPECT_NE(recorder.errors()[0].what.find("send queue full"), std::string::npos);
  EXPECT_EQ(c.counters().send_queue_depth, 0u);
}

TEST(ConnectionTest, StopFromACallbackEndsDeliveryAtOnce) {
  FakeServer server;
  Recorder recorder;
  std::atomic<Connection*> self{nullptr};
  ConnectionCallbacks callbacks = recorder.Callbacks();
  auto record = callbacks.on_line;
  callbacks.on_line = [&](std::string_view line, double t) {
    record(line, t);
    if (Connection* c = self.load()) c->Stop();  // only requests the stop
  };
  Connection c(OptionsFor(server.port()), callbacks);
  self = &c;
  ASSERT_TRUE(c.Start().ok());
  ASSERT_TRUE(server.Accept());
  ASSERT_TRUE(server.SendRaw("STA {Time 1}\r\nSTA {Time 2}\r\n"));
  ASSERT_TRUE(recorder.WaitForLines(1));
  c.Stop();  // joins
  EXPECT_EQ(c.state(), ConnectionState::kStopped);
  EXPECT_EQ(recorder.lines(), std::vector<std::string>{"STA {Time 1}"});
}

}  // namespace
}  // namespace manifold::usarsim::client::testing

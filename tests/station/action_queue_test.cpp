// The operator's action queue: a token bucket (burst, then the sustained rate) and a capacity,
// both refusing with a reason; pushes from several threads while the control loop drains.
#include "station/action_queue.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

namespace manifold::station {
namespace {

web::Action Pause(const std::string& robot) { return {web::ActionKind::kPause, robot, {}}; }

TEST(ActionQueue, ABurstThenTheSustainedRate) {
  ActionQueue q({.capacity = 100, .max_per_s = 5.0, .burst = 10.0});
  for (int i = 0; i < 10; ++i) EXPECT_TRUE(q.Push(Pause("R" + std::to_string(i)), 100.0).ok());
  const Status over = q.Push(Pause("R10"), 100.0);
  ASSERT_FALSE(over.ok());
  EXPECT_NE(over.error().Message().find("too many actions"), std::string::npos);
  // One second later: five more (5 a second), not six.
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(q.Push(Pause("S"), 101.0).ok()) << i;
  EXPECT_FALSE(q.Push(Pause("S"), 101.0).ok());
  // A long quiet spell refills the bucket to the burst, not beyond.
  for (int i = 0; i < 10; ++i) EXPECT_TRUE(q.Push(Pause("T"), 1000.0).ok()) << i;
  EXPECT_FALSE(q.Push(Pause("T"), 1000.0).ok());
  EXPECT_EQ(q.accepted(), 25u);
  EXPECT_EQ(q.refused(), 3u);
  const auto drained = q.Drain();
  ASSERT_EQ(drained.size(), 25u);
  EXPECT_EQ(drained.front().robot, "R0");  // oldest first
  EXPECT_EQ(drained[9].robot, "R9");
  EXPECT_TRUE(q.Drain().empty());
}

TEST(ActionQueue, AFullQueueSaysTheStationIsBusyUntilDrained) {
  ActionQueue q({.capacity = 3, .max_per_s = 1000.0, .burst = 1000.0});
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(q.Push(Pause("R"), 0.0).ok());
  const Status full = q.Push(Pause("R"), 0.0);
  ASSERT_FALSE(full.ok());
  EXPECT_NE(full.error().Message().find("busy: 3 actions waiting"), std::string::npos);
  EXPECT_EQ(q.Drain().size(), 3u);
  EXPECT_TRUE(q.Push(Pause("R"), 0.0).ok());
}

TEST(ActionQueue, PushesFromTwoThreadsWhileTheLoopDrains) {
  ActionQueue q({.capacity = 64, .max_per_s = 1e9, .burst = 1e9});
  std::atomic<bool> done{false};
  std::atomic<std::size_t> ok{0};
  auto pusher = [&] {
    for (int i = 0; i < 2000; ++i) ok += q.Push(Pause("R"), 0.0).ok() ? 1 : 0;
  };
  std::thread a(pusher), b(pusher);
  std::size_t drained = 0;
  std::thread loop([&] {
    while (!done) drained += q.Drain().size();
  });
  a.join();
  b.join();
  done = true;
  loop.join();
  drained += q.Drain().size();
  EXPECT_EQ(drained, ok.load());
  EXPECT_EQ(q.accepted() + q.refused(), 4000u);
  EXPECT_EQ(q.accepted(), ok.load());
}

}  // namespace
}  // namespace manifold::station

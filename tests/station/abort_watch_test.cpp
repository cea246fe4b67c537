// The abort watch: its action runs once when the flag is set, never before, and not at all when
// the watch ends first.
#include "station/abort_watch.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

namespace manifold::station {
namespace {

using namespace std::chrono_literals;

TEST(AbortWatch, RunsItsActionOnceWhenTheFlagIsSet) {
  std::atomic<bool> flag{false};
  std::atomic<int> runs{0};
  AbortWatch watch(
      &flag, [&] { runs.fetch_add(1); }, 0.001);
  std::this_thread::sleep_for(20ms);  // 20 polls of a clear flag
  EXPECT_EQ(runs.load(), 0);
  EXPECT_FALSE(watch.fired());
  flag.store(true);
  for (int i = 0; i < 500 && runs.load() == 0; ++i) std::this_thread::sleep_for(2ms);
  EXPECT_EQ(runs.load(), 1);
  EXPECT_TRUE(watch.fired());
  std::this_thread::sleep_for(10ms);  // still set: no second run
  EXPECT_EQ(runs.load(), 1);
}

TEST(AbortWatch, EndsWithoutRunningWhenTheFlagStaysClear) {
  std::atomic<bool> flag{false};
  std::atomic<int> runs{0};
  {
    AbortWatch watch(&flag, [&] { runs.fetch_add(1); });
  }
  flag.store(true);
  std::this_thread::sleep_for(20ms);
  EXPECT_EQ(runs.load(), 0);
}

}  // namespace
}  // namespace manifold::station

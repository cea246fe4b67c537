// When the station asks again for the laser's CONF / GEO: at most three times, 0.5, 1.5 and
// 3.5 s of sensor time after the first held reading (all before the decoder's 5 s bound), and
// never while nothing waits.
#include "station/laser_reask.h"

#include <gtest/gtest.h>

#include <vector>

namespace manifold::station {
namespace {

// The sensor times (readings every 0.1 s from t0 to t1) at which Step says to ask.
std::vector<double> AsksBetween(LaserReask& r, double t0, double t1, bool awaiting = true) {
  std::vector<double> out;
  for (int i = 0; t0 + 0.1 * i <= t1 + 1e-9; ++i) {
    const double t = t0 + 0.1 * i;
    if (r.Step(awaiting, t)) out.push_back(t);
  }
  return out;
}

TEST(LaserReask, AsksThreeTimesWithBackoffThenStops) {
  LaserReask r;
  const auto asks = AsksBetween(r, 10.0, 20.0);
  ASSERT_EQ(asks.size(), 3u);
  EXPECT_NEAR(asks[0], 10.5, 1e-6);
  EXPECT_NEAR(asks[1], 11.5, 1e-6);
  EXPECT_NEAR(asks[2], 13.5, 1e-6);
  EXPECT_EQ(r.asked(), 3);
}

TEST(LaserReask, NothingWaitingIsNoAskAndAnsweredRepliesStartTheCountAgain) {
  LaserReask r;
  EXPECT_TRUE(AsksBetween(r, 0.0, 10.0, false).empty());
  EXPECT_EQ(AsksBetween(r, 10.0, 11.0).size(), 1u);  // asked once, then the replies came
  EXPECT_FALSE(r.Step(false, 11.1));
  EXPECT_EQ(r.asked(), 0);
  const auto again = AsksBetween(r, 30.0, 40.0);  // a new spawn that waits again
  ASSERT_EQ(again.size(), 3u);
  EXPECT_NEAR(again[0], 30.5, 1e-6);
}

TEST(LaserReask, AClockThatGoesBackStartsTheWaitAgain) {
  LaserReask r;
  EXPECT_EQ(AsksBetween(r, 50.0, 60.0).size(), 3u);
  const auto restarted = AsksBetween(r, 1.0, 2.0);  // a restarted server's clock
  ASSERT_EQ(restarted.size(), 1u);
  EXPECT_NEAR(restarted[0], 1.5, 1e-6);
}

}  // namespace
}  // namespace manifold::station

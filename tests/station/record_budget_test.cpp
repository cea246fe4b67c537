#include "station/record_budget.h"

#include <gtest/gtest.h>

namespace manifold::station {
namespace {

TEST(RecordBudget, RecordsTheFirstLinesOfEachWindowAndCountsTheRest) {
  RecordBudget b({.lines = 3, .window_s = 5.0});
  int recorded = 0;
  for (int k = 0; k < 10; ++k) recorded += b.Allow(1.0 + 0.1 * k, 100) ? 1 : 0;
  EXPECT_EQ(recorded, 3);
  EXPECT_FALSE(b.TakeSkipped(2.0).has_value());  // the window (from 1.0 s) is not over
  const auto skipped = b.TakeSkipped(6.5);
  ASSERT_TRUE(skipped.has_value());
  EXPECT_EQ(skipped->lines, 7u);
  EXPECT_EQ(skipped->bytes, 700u);
  EXPECT_FALSE(b.TakeSkipped(6.6).has_value());  // told once
  // A new window records again.
  EXPECT_TRUE(b.Allow(6.5, 100));
}

TEST(RecordBudget, TheEndTellsWhatIsLeftAndAClockThatWentBackStartsAWindow) {
  RecordBudget b({.lines = 1, .window_s = 5.0});
  EXPECT_TRUE(b.Allow(10.0, 5));
  EXPECT_FALSE(b.Allow(10.5, 5));
  const auto end = b.TakeSkipped(10.6, true);
  ASSERT_TRUE(end.has_value());
  EXPECT_EQ(end->lines, 1u);
  EXPECT_TRUE(b.Allow(3.0, 5));  // the session clock restarted
  RecordBudget none({.lines = 0, .window_s = 5.0});
  EXPECT_FALSE(none.Allow(0.0, 1));
}

}  // namespace
}  // namespace manifold::station

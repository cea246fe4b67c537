// The queue between connection and SLAM: bounded in events and in bytes, the oldest scan dropped
// and counted over either bound, sightings kept, order kept.
#include "station/input_queue.h"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

namespace manifold::station {
namespace {

QueuedInput Scan(std::size_t beams, double t) {
  auto s = std::make_shared<scan::LaserScan>();
  s->timestamp_s = t;
  s->ranges_m.assign(beams, 1.0f);
  ScanInput in;
  in.robot = "Robot1";
  in.scan = s;
  return {in, t};
}

QueuedInput Sighting(double t) {
  SightingInput s;
  s.robot = "Robot1";
  s.timestamp_s = t;
  return {s, t};
}

double TimeOf(const QueuedInput& q) { return q.receive_s; }

TEST(InputBytes, CountsTheScansRanges) {
  const std::size_t small = InputBytes(Scan(181, 0).event);
  const std::size_t large = InputBytes(Scan(8192, 0).event);
  EXPECT_GE(small, 181 * sizeof(float));
  EXPECT_LT(small, 181 * sizeof(float) + 1024);  // the objects around the ranges: < 1 KiB
  EXPECT_GE(large - small, (8192 - 181) * sizeof(float));
}

TEST(InputQueue, OverTheEventBoundTheOldestScanGoesAndSightingsStay) {
  InputQueue q({3, std::size_t{1} << 30});
  q.Push(Sighting(0));
  for (int i = 1; i <= 4; ++i) q.Push(Scan(181, i));
  EXPECT_EQ(q.stats().depth, 3u);
  EXPECT_EQ(q.stats().scans_dropped, 2u);
  EXPECT_EQ(q.stats().scans_dropped_for_bytes, 0u);
  std::vector<double> times;
  while (auto e = q.Pop()) times.push_back(TimeOf(*e));
  EXPECT_EQ(times, (std::vector<double>{0, 3, 4}));
  EXPECT_EQ(q.stats().bytes, 0u);
}

TEST(InputQueue, OverTheByteBoundTheOldestScansGoAndAreCountedApart) {
  const std::size_t scan_bytes = InputBytes(Scan(8192, 0).event);
  // Room for 3 large scans in bytes, 256 in events: a laser of many beams is held by the bytes.
  InputQueue q({256, 3 * scan_bytes + scan_bytes / 2});
  for (int i = 0; i < 10; ++i) q.Push(Scan(8192, i));
  EXPECT_EQ(q.stats().depth, 3u);
  EXPECT_LE(q.stats().bytes, 3 * scan_bytes + scan_bytes / 2);
  EXPECT_LE(q.stats().max_bytes, 3 * scan_bytes + scan_bytes / 2);
  EXPECT_EQ(q.stats().scans_dropped, 7u);
  EXPECT_EQ(q.stats().scans_dropped_for_bytes, 7u);
  const auto first = q.Pop();
  ASSERT_TRUE(first.has_value());
  EXPECT_NEAR(TimeOf(*first), 7.0, 1e-12);  // the newest three are kept, oldest first
  // Small scans fit many to the same bytes.
  InputQueue small({256, 3 * scan_bytes + scan_bytes / 2});
  for (int i = 0; i < 100; ++i) small.Push(Scan(181, i));
  EXPECT_EQ(small.stats().depth, 100u);
  EXPECT_EQ(small.stats().scans_dropped, 0u);
}

TEST(InputQueue, TheNewestInputIsKeptEvenAloneOverTheBound) {
  InputQueue q({256, 100});
  q.Push(Sighting(0));
  q.Push(Scan(1000, 1));  // alone larger than 100 bytes
  EXPECT_EQ(q.stats().depth, 1u);
  EXPECT_EQ(q.stats().others_dropped, 1u);  // no scan to drop: the sighting went
  const auto e = q.Pop();
  ASSERT_TRUE(e.has_value());
  EXPECT_NEAR(TimeOf(*e), 1.0, 1e-12);
  EXPECT_FALSE(q.Pop().has_value());
}

}  // namespace
}  // namespace manifold::station

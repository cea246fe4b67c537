#include "usarsim/framer.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

namespace manifold::usarsim {
namespace {

struct Collected {
  std::vector<std::string> lines;
  std::vector<std::size_t> too_long;  // lengths of discarded lines
};

LineFramer::Sink Into(Collected& c) {
  return [&c](const FramedLine& l) {
    if (l.too_long) {
      c.too_long.push_back(l.length);
    } else {
      c.lines.emplace_back(l.text);
    }
  };
}

const std::string kStream =
    "NFO {Gametype BotDeathMatch} {Level EmptyRoom} {TimeLimit 20}\r\n"
    "STA {Time 1.0} {Battery 5}\n"
    "\r\n\n\r"
    "SEN {Type INS}\n\r"
    "GETSTARTPOSES\r"
    "DRIVE {Left 1} {Right 1}\r\n";
const std::vector<std::string> kLines = {
    "NFO {Gametype BotDeathMatch} {Level EmptyRoom} {TimeLimit 20}", "STA {Time 1.0} {Battery 5}",
    "SEN {Type INS}", "GETSTARTPOSES", "DRIVE {Left 1} {Right 1}"};

TEST(LineFramer, AllLineEndsAndBlankLines) {
  LineFramer f;
  Collected c;
  EXPECT_EQ(f.Feed(kStream, Into(c)), kLines.size());
  EXPECT_EQ(c.lines, kLines);
  EXPECT_EQ(f.pending_bytes(), 0u);
  EXPECT_EQ(f.lines(), kLines.size());
}

TEST(LineFramer, SplitAtEveryBytePosition) {
  for (std::size_t cut = 0; cut <= kStream.size(); ++cut) {
    LineFramer f;
    Collected c;
    f.Feed(std::string_view(kStream).substr(0, cut), Into(c));
    f.Feed(std::string_view(kStream).substr(cut), Into(c));
    ASSERT_EQ(c.lines, kLines) << "cut at " << cut;
  }
}

TEST(LineFramer, ByteByByteAndRandomSplits) {
  std::mt19937 rng(42);
  for (int trial = 0; trial < 200; ++trial) {
    LineFramer f;
    Collected c;
    std::size_t pos = 0;
    while (pos < kStream.size()) {
      const std::size_t n = std::uniform_int_distribution<std::size_t>(0, 9)(rng);
      f.Feed(std::string_view(kStream).substr(pos, n), Into(c));
      pos += n;
    }
    ASSERT_EQ(c.lines, kLines) << "trial " << trial;
  }
}

TEST(LineFramer, PartialLineWaitsThenFinishDeliversIt) {
  LineFramer f;
  Collected c;
  EXPECT_EQ(f.Feed("STA {Time", Into(c)), 0u);
  EXPECT_EQ(f.pending_bytes(), 9u);
  EXPECT_EQ(f.Finish(Into(c)), 1u);
  ASSERT_EQ(c.lines.size(), 1u);
  EXPECT_EQ(c.lines[0], "STA {Time");
  EXPECT_EQ(f.Finish(Into(c)), 0u);
}

TEST(LineFramer, TooLongLineIsReportedDiscardedAndBounded) {
  const std::size_t max = 1024;
  LineFramer f(max);
  Collected c;
  f.Feed("A {x 1}\n", Into(c));
  const std::string big(10 * max, 'x');
  for (int i = 0; i < 10; ++i) {  // a 100 KiB line fed in pieces
    f.Feed(big, Into(c));
    EXPECT_LE(f.buffer_capacity(), max);
    EXPECT_TRUE(f.discarding());
  }
  f.Feed("tail\r\nB {y 2}\n", Into(c));
  EXPECT_EQ(c.lines, (std::vector<std::string>{"A {x 1}", "B {y 2}"}));
  ASSERT_EQ(c.too_long.size(), 1u);
  EXPECT_EQ(c.too_long[0], 100 * max + 4);
  EXPECT_EQ(f.too_long_lines(), 1u);
  EXPECT_FALSE(f.discarding());
}

TEST(LineFramer, LineOfExactlyTheBoundPasses) {
  LineFramer f(16);
  Collected c;
  f.Feed(std::string(16, 'a') + "\n" + std::string(17, 'b') + "\n", Into(c));
  ASSERT_EQ(c.lines.size(), 1u);
  EXPECT_EQ(c.lines[0].size(), 16u);
  EXPECT_EQ(c.too_long.size(), 1u);
}

// Found by the fuzzer: std::string::reserve may round up to twice the old capacity, so a
// 64-byte bound once held an 80-byte buffer. The buffer must stay within the bound at any split.
TEST(LineFramer, CapacityNeverExceedsTheBoundAtAnySplit) {
  const std::string line = "SEN {Type Touch} {Name Touch Touch False}\r\n";
  for (std::size_t max : {16u, 30u, 40u, 64u}) {
    for (std::size_t cut = 0; cut <= line.size(); ++cut) {
      LineFramer f(max);
      Collected c;
      f.Feed(std::string_view(line).substr(0, cut), Into(c));
      ASSERT_LE(f.buffer_capacity(), max) << "max " << max << " cut " << cut;
      f.Feed(std::string_view(line).substr(cut), Into(c));
      ASSERT_LE(f.buffer_capacity(), max) << "max " << max << " cut " << cut;
    }
    LineFramer bytewise(max);
    Collected c;
    for (char ch : std::string(3 * max, 'a') + "\n" + line) {
      bytewise.Feed(std::string_view(&ch, 1), Into(c));
      ASSERT_LE(bytewise.buffer_capacity(), max);
    }
    EXPECT_EQ(c.too_long.size(), 1u + (line.size() - 2 > max ? 1u : 0u));
  }
}

TEST(LineFramer, OneMegabyteLineWithDefaultBound) {
  LineFramer f;
  Collected c;
  std::string mb(1 << 20, '{');
  f.Feed(mb, Into(c));
  EXPECT_LE(f.buffer_capacity(), kMaxLineBytes);
  f.Feed("\nSEN {Type INS}\n", Into(c));
  EXPECT_EQ(c.lines, std::vector<std::string>{"SEN {Type INS}"});
  ASSERT_EQ(c.too_long.size(), 1u);
  EXPECT_EQ(c.too_long[0], std::size_t{1} << 20);
}

TEST(LineFramer, ResetForgetsPartialLine) {
  LineFramer f;
  Collected c;
  f.Feed("garbage", Into(c));
  f.Reset();
  f.Feed("OK\n", Into(c));
  EXPECT_EQ(c.lines, std::vector<std::string>{"OK"});
}

}  // namespace
}  // namespace manifold::usarsim

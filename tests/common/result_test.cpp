#include "common/ids.h"
#include "common/result.h"

#include <gtest/gtest.h>

#include <unordered_set>

namespace manifold {
namespace {

Result<int> Half(int x) {
  if (x % 2 != 0) return Error{"odd number " + std::to_string(x), "Half"};
  return x / 2;
}

TEST(Result, CarriesValueOrError) {
  auto a = Half(8);
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(*a, 4);
  auto b = Half(3);
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.error().Message(), "Half: odd number 3");
  EXPECT_EQ(b.error().In("caller").Message(), "caller: Half: odd number 3");
  EXPECT_EQ((Error{"x", ""}.In("top").Message()), "top: x");
}

TEST(Ids, OrderHashAndPrint) {
  NodeId a{RobotId{1}, 2}, b{RobotId{1}, 3}, c{RobotId{2}, 0};
  EXPECT_LT(a, b);
  EXPECT_LT(b, c);
  std::unordered_set<NodeId> set{a, b, c, a};
  EXPECT_EQ(set.size(), 3u);
  EXPECT_EQ(ToString(b), "r1/3");
  EXPECT_EQ(ToString(LandmarkId{LandmarkType::kVictim, 7}), "victim:7");
}

}  // namespace
}  // namespace manifold

#include "station/tag_drop.h"

#include <gtest/gtest.h>

namespace manifold::station {
namespace {

LandmarkEstimate Tag(double x, double y, LandmarkType type = LandmarkType::kRfid) {
  LandmarkEstimate l;
  l.id = LandmarkId{type, 1};
  l.world_p = {x, y};
  return l;
}

TEST(TagDrop, ATagEveryMetresDrivenSinceTheLastDrop) {
  config::RfidDropPolicy policy;  // every 6 m, 4 m apart, at most 20
  TagDropState state;
  EXPECT_FALSE(ShouldDropTag(policy, state, 5.9, {0, 0}, {}));
  EXPECT_TRUE(ShouldDropTag(policy, state, 6.0, {0, 0}, {}));
  NoteTagDropped(state, 6.0);
  EXPECT_EQ(state.drops_requested, 1);
  EXPECT_FALSE(ShouldDropTag(policy, state, 11.9, {0, 0}, {}));
  EXPECT_TRUE(ShouldDropTag(policy, state, 12.0, {0, 0}, {}));
}

TEST(TagDrop, NoTagNearAKnownTagButVictimsDoNotCount) {
  config::RfidDropPolicy policy;
  const TagDropState state;
  EXPECT_FALSE(ShouldDropTag(policy, state, 10.0, {0, 0}, {Tag(3.9, 0.0)}));
  EXPECT_TRUE(ShouldDropTag(policy, state, 10.0, {0, 0}, {Tag(4.1, 0.0)}));
  EXPECT_TRUE(ShouldDropTag(policy, state, 10.0, {0, 0}, {Tag(1.0, 0.0, LandmarkType::kVictim)}));
}

TEST(TagDrop, AtMostMaxTagsAndNoneWhenDisabled) {
  config::RfidDropPolicy policy;
  policy.max_tags = 2;
  TagDropState state;
  NoteTagDropped(state, 6.0);
  NoteTagDropped(state, 12.0);
  EXPECT_FALSE(ShouldDropTag(policy, state, 100.0, {0, 0}, {}));
  policy.max_tags = 20;
  policy.enabled = false;
  EXPECT_FALSE(ShouldDropTag(policy, TagDropState{}, 100.0, {0, 0}, {}));
}

}  // namespace
}  // namespace manifold::station

#include "mapping/label_placement.h"

#include <gtest/gtest.h>

namespace manifold::mapping {
namespace {

TEST(LabelPlacement, ALabelAloneGoesRightOfItsAnchor) {
  const auto boxes = PlaceLabels({{100, 100, 30, 12}}, 400, 300);
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_EQ(boxes[0].x, 107);  // the marker's 6 px and a 1 px gap
  EXPECT_EQ(boxes[0].y, 94);   // centred on the anchor's row
}

TEST(LabelPlacement, LabelsOfNearbyMarkersDoNotCoverEachOtherOrTheMarkers) {
  // A robot's end next to a tag and a victim, 10 px apart (the office run where "Robot4" was
  // written over tag 19).
  const std::vector<LabelRequest> labels = {
      {200, 150, 14, 16, 12}, {210, 150, 52, 14, 8}, {205, 158, 18, 11, 7}, {195, 145, 18, 11, 7}};
  const auto boxes = PlaceLabels(labels, 400, 300);
  ASSERT_EQ(boxes.size(), labels.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      EXPECT_EQ(boxes[i].Overlap(boxes[j]), 0) << i << " and " << j;
    }
    for (const LabelRequest& l : labels) {  // no label over any marker
      const int m = l.marker_half_px;
      EXPECT_EQ(boxes[i].Overlap({l.anchor_x - m, l.anchor_y - m, 2 * m, 2 * m}), 0) << i;
    }
  }
}

TEST(LabelPlacement, ALabelAtTheImageEdgeTurnsInside) {
  const auto boxes = PlaceLabels({{395, 5, 40, 12}}, 400, 300);
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_GE(boxes[0].x, 0);
  EXPECT_LE(boxes[0].x + boxes[0].width, 400);
  EXPECT_GE(boxes[0].y, 0);
}

TEST(LabelPlacement, TheFirstLabelsKeepTheirPlaceWhenSpaceRunsOut) {
  // Nine labels on one anchor: the first takes the best place, the rest go around it; where no
  // place is free a label still gets one (the least covered), never none.
  std::vector<LabelRequest> labels(9, LabelRequest{200, 150, 20, 10});
  const auto boxes = PlaceLabels(labels, 400, 300);
  ASSERT_EQ(boxes.size(), 9u);
  EXPECT_EQ(boxes[0].x, 207);
  for (std::size_t i = 1; i < 8; ++i) EXPECT_EQ(boxes[i].Overlap(boxes[0]), 0) << i;
}

TEST(PixelBox, OverlapIsTheSharedArea) {
  EXPECT_EQ((PixelBox{0, 0, 10, 10}.Overlap({5, 5, 10, 10})), 25);
  EXPECT_EQ((PixelBox{0, 0, 10, 10}.Overlap({10, 0, 5, 5})), 0);  // edges touch only
}

}  // namespace
}  // namespace manifold::mapping

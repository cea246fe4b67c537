// The server runs of RFID tags (issue 13, landmark_runs.h): IDs of a later run are the graph's
// own, undone for the outputs, and runs of one ID are one landmark only where they agree.
#include "station/landmark_runs.h"

#include <gtest/gtest.h>

namespace manifold::station {
namespace {

using geometry::Point2;

TEST(LandmarkRuns, ALaterRunsTagIsAnotherLandmarkWithTheSameServerId) {
  const LandmarkId tag{LandmarkType::kRfid, 10000};
  EXPECT_EQ(InRun(tag, 0), tag);
  const LandmarkId later = InRun(tag, 2);
  EXPECT_NE(later, tag);
  EXPECT_EQ(ServerIdOf(later), tag);
  EXPECT_EQ(RunOf(later), 2);
  EXPECT_EQ(RunOf(tag), 0);
  // Victims: the same world's victims after a restart, the same IDs.
  const LandmarkId victim{LandmarkType::kVictim, 3};
  EXPECT_EQ(InRun(victim, 1), victim);
}

TEST(LandmarkRuns, RunsOfOneIdAreOneLandmarkOnlyWhereTheirPositionsAgree) {
  const LandmarkId a{LandmarkType::kRfid, 10000};
  const LandmarkId b = InRun(a, 1), c = InRun(a, 2), d = InRun(a, 3);
  const LandmarkId other{LandmarkType::kRfid, 7};
  const std::map<LandmarkId, Point2> means = {
      {a, {0.0, 0.0}},       // run 0
      {b, {6.0, 0.0}},       // run 1: 6 m away, another tag
      {c, {1.2, 0.0}},       // run 2: within 1.5 m of run 0: the same tag
      {d, {2.6, 0.0}},       // run 3: 1.4 m from run 2, 2.6 m from run 0: joined through run 2
      {other, {0.1, 0.0}}};  // another ID is never merged, however near
  const auto as = MergeAgreeingRuns(means, 1.5);
  EXPECT_EQ(as.at(a), a);
  EXPECT_EQ(as.at(b), b);
  EXPECT_EQ(as.at(c), a);
  EXPECT_EQ(as.at(d), a);
  EXPECT_EQ(as.at(other), other);
}

}  // namespace
}  // namespace manifold::station

// Teammates masked out of a scan: only the beams ending on another robot's body go, and the
// positions are looked up at the scan's time.
#include "station/team_mask.h"

#include <gtest/gtest.h>

#include <cmath>

namespace manifold::station {
namespace {

std::shared_ptr<const scan::LaserScan> Fan(double range) {
  auto s = std::make_shared<scan::LaserScan>();
  s->angle_min_rad = -M_PI / 2;
  s->angle_increment_rad = M_PI / 180;
  s->range_min_m = 0.1;
  s->range_max_m = 20.0;
  s->ranges_m.assign(181, static_cast<float>(range));
  return s;
}

TEST(TeamMask, OnlyBeamsEndingOnATeammateAreTakenOut) {
  auto scan = Fan(3.0);
  // A teammate straight ahead at 3 m: the beams within 0.5 m of it end on its body.
  const geometry::SE2 pose(1.0, 2.0, 0.0);
  auto masked = MaskTeammates(scan, pose, {{4.0, 2.0}}, 0.5);
  ASSERT_NE(masked, scan);
  int nan = 0;
  for (std::size_t i = 0; i < masked->ranges_m.size(); ++i) {
    const double a = masked->BeamAngle(i);
    const double lateral = 3.0 * std::abs(std::sin(a)), along = 3.0 * std::cos(a);
    const bool on_body = std::hypot(along - 3.0, lateral) < 0.5;
    EXPECT_EQ(std::isnan(masked->ranges_m[i]), on_body) << i;
    nan += std::isnan(masked->ranges_m[i]);
  }
  EXPECT_GE(nan, 15);  // ~2 * asin(0.5 / 3) = 19 deg
  EXPECT_LE(nan, 21);
  // No teammate near any beam end: the very same scan comes back.
  EXPECT_EQ(MaskTeammates(scan, pose, {{-30.0, 2.0}}, 0.5), scan);
  EXPECT_EQ(MaskTeammates(scan, pose, {}, 0.5), scan);
}

TEST(TeamMask, OthersAreLookedUpAtTheScanTimeAndNeverIncludeTheRobotItself) {
  std::vector<TeammatePositions> team = {
      {RobotId{0}, {{0.0, {0, 0}}, {1.0, {1, 0}}}},
      {RobotId{1}, {{0.0, {5, 5}}, {0.9, {6, 5}}, {2.0, {7, 5}}}},
  };
  auto others = OthersAt(team, RobotId{0}, 1.0);
  ASSERT_EQ(others.size(), 1u);
  EXPECT_NEAR(others[0].x, 6.0, 1e-12);  // the sample nearest in time
  EXPECT_TRUE(OthersAt(team, RobotId{0}, 10.0).empty());  // too far in time
  EXPECT_EQ(OthersAt(team, RobotId{2}, 0.0).size(), 2u);
}

}  // namespace
}  // namespace manifold::station

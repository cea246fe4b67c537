#include "mapping/cleared_area.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace manifold::mapping {
namespace {

constexpr double kRes = 0.05;

// A 20 m x 20 m grid centred on the origin, every cell free.
grid::OccupancyGrid OpenRoom() {
  grid::GridOptions o;
  o.resolution_m = kRes;
  grid::OccupancyGrid g(o, {-10.0, -10.0}, 400, 400);
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) g.SetLogOdds({x, y}, o.clamp_min);
  }
  return g;
}

void SetRect(grid::OccupancyGrid& g, geometry::Point2 lo, geometry::Point2 hi, float log_odds) {
  const grid::CellIndex a = g.WorldToCell(lo), b = g.WorldToCell(hi);
  for (int y = a.y; y <= b.y; ++y) {
    for (int x = a.x; x <= b.x; ++x) g.SetLogOdds({x, y}, log_odds);
  }
}

bool Cleared(const grid::OccupancyGrid& g, const ClearedArea& a, geometry::Point2 p) {
  return a.cells[g.Linear(g.WorldToCell(p))] != 0;
}

const VictimSensorView kView{3.0, std::numbers::pi / 3.0, {}};

TEST(ClearedArea, AnOpenRoomClearsTheSensorsSector) {
  const grid::OccupancyGrid g = OpenRoom();
  const std::vector<geometry::SE2> poses = {geometry::SE2(0.0, 0.0, 0.0)};
  const ClearedArea a = ComputeClearedArea(g, kView, poses);
  const double sector_m2 = 0.5 * 3.0 * 3.0 * kView.fov_rad;  // 4.71 m²
  EXPECT_NEAR(a.area_m2, sector_m2, 0.02 * sector_m2);
  EXPECT_NEAR(a.area_m2, static_cast<double>(a.cleared_cells) * kRes * kRes, 1e-9);
  // Every cleared cell's centre lies in the sector.
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      if (a.cells[g.Linear({x, y})] == 0) continue;
      const geometry::Point2 c = g.CellCenter({x, y});
      ASSERT_LE(c.Norm(), 3.0 + 1e-9);  // cells whose centre is in the cone
      ASSERT_LE(std::abs(std::atan2(c.y, c.x)), kView.fov_rad / 2.0 + 1e-9) << c.x << "," << c.y;
    }
  }
  EXPECT_TRUE(Cleared(g, a, {2.8, 0.0}));
  EXPECT_FALSE(Cleared(g, a, {-0.5, 0.0}));  // behind
  EXPECT_FALSE(Cleared(g, a, {0.5, 1.0}));   // outside the 60 degree cone
}

TEST(ClearedArea, WallsHideWhatIsBehindThem) {
  grid::OccupancyGrid g = OpenRoom();
  SetRect(g, {1.5, -3.0}, {1.55, 3.0}, g.options().clamp_max);  // a wall across the sector
  const std::vector<geometry::SE2> poses = {geometry::SE2(0.0, 0.0, 0.0)};
  const ClearedArea a = ComputeClearedArea(g, kView, poses);
  EXPECT_TRUE(Cleared(g, a, {1.4, 0.0}));
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      if (a.cells[g.Linear({x, y})] != 0) {
        ASSERT_LT(g.CellCenter({x, y}).x, 1.5);
      }
    }
  }
  // The part of the sector in front of the wall: a triangle of height 1.5 m.
  const double front_m2 = 1.5 * 1.5 * std::tan(kView.fov_rad / 2.0);
  EXPECT_NEAR(a.area_m2, front_m2, 0.03 * front_m2);
}

TEST(ClearedArea, AShortUnknownGapIsCrossedALongOneStopsTheRay) {
  grid::OccupancyGrid g = OpenRoom();
  SetRect(g, {1.0, -0.5}, {1.04, 0.5}, 0.0f);  // one unknown cell thick, at x = 1.0
  SetRect(g, {2.0, -0.5}, {2.24, 0.5}, 0.0f);  // five cells thick, at x = 2.0
  const std::vector<geometry::SE2> poses = {geometry::SE2(0.0, 0.0, 0.0)};
  const ClearedArea a = ComputeClearedArea(g, kView, poses);
  EXPECT_FALSE(Cleared(g, a, {1.02, 0.0}));  // unknown cells are never cleared
  EXPECT_TRUE(Cleared(g, a, {1.5, 0.0}));    // crossed the thin gap
  EXPECT_FALSE(Cleared(g, a, {2.5, 0.0}));   // stopped by the thick one
  EXPECT_TRUE(Cleared(g, a, {2.5, 1.2}));    // beside it, rays go on
}

TEST(ClearedArea, TheMountTurnsTheSector) {
  const grid::OccupancyGrid g = OpenRoom();
  VictimSensorView view = kView;
  view.robot_T_sensor = geometry::SE2(0.2, 0.0, std::numbers::pi / 2.0);  // looks left
  const std::vector<geometry::SE2> poses = {geometry::SE2(1.0, 1.0, 0.0)};
  const ClearedArea a = ComputeClearedArea(g, view, poses);
  EXPECT_TRUE(Cleared(g, a, {1.2, 3.5}));
  EXPECT_FALSE(Cleared(g, a, {3.5, 1.0}));
}

TEST(ClearedArea, PosesAddUpAndNoPoseClearsNothing) {
  const grid::OccupancyGrid g = OpenRoom();
  EXPECT_EQ(ComputeClearedArea(g, kView, {}).cleared_cells, 0u);
  const std::vector<geometry::SE2> two = {geometry::SE2(0.0, 0.0, 0.0),
                                          geometry::SE2(0.0, 0.0, std::numbers::pi)};
  const double one = ComputeClearedArea(g, kView, std::span(two).first(1)).area_m2;
  EXPECT_NEAR(ComputeClearedArea(g, kView, two).area_m2, 2.0 * one, 0.02 * one);
}

TEST(ClearedArea, FreeAreaCountsFreeCells) {
  grid::OccupancyGrid g = OpenRoom();
  EXPECT_NEAR(FreeArea(g), 400.0, 1e-9);
  SetRect(g, {0.0, 0.0}, {0.99, 0.99}, g.options().clamp_max);  // 1 m² of wall
  EXPECT_NEAR(FreeArea(g), 399.0, 1e-9);
}

}  // namespace
}  // namespace manifold::mapping

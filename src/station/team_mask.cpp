#include "station/team_mask.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace manifold::station {

std::vector<geometry::Point2> OthersAt(const std::vector<TeammatePositions>& team, RobotId self,
                                       double time_s, double max_dt_s) {
  std::vector<geometry::Point2> out;
  for (const TeammatePositions& t : team) {
    if (t.robot == self || t.positions.empty()) continue;
    auto it = std::lower_bound(t.positions.begin(), t.positions.end(), time_s,
                               [](const auto& p, double t) { return p.first < t; });
    const std::pair<double, geometry::Point2>* best = nullptr;
    if (it != t.positions.end()) best = &*it;
    if (it != t.positions.begin()) {
      const auto& prev = *(it - 1);
      if (best == nullptr || time_s - prev.first < best->first - time_s) best = &prev;
    }
    if (best != nullptr && std::abs(best->first - time_s) <= max_dt_s) out.push_back(best->second);
  }
  return out;
}

std::vector<geometry::Point2> TeammatesInReach(const scan::LaserScan& scan,
                                               const geometry::SE2& world_T_robot,
                                               const std::vector<geometry::Point2>& others,
                                               double radius_m) {
  const geometry::Point2 laser = (world_T_robot * scan.robot_T_laser).translation();
  const double reach = scan.range_max_m + radius_m;
  std::vector<geometry::Point2> near;
  for (const auto& o : others) {
    if ((o - laser).Norm() < reach) near.push_back(o);
  }
  return near;
}

std::shared_ptr<const scan::LaserScan> MaskTeammates(
    const std::shared_ptr<const scan::LaserScan>& scan, const geometry::SE2& world_T_robot,
    const std::vector<geometry::Point2>& others, double radius_m) {
  if (!scan || others.empty()) return scan;
  const geometry::SE2 world_T_laser = world_T_robot * scan->robot_T_laser;
  const std::vector<geometry::Point2> near =
      TeammatesInReach(*scan, world_T_robot, others, radius_m);
  if (near.empty()) return scan;
  std::shared_ptr<scan::LaserScan> masked;
  const double r2 = radius_m * radius_m;
  for (std::size_t i = 0; i < scan->ranges_m.size(); ++i) {
    const double r = scan->ranges_m[i];
    if (!std::isfinite(r)) continue;
    const double a = scan->BeamAngle(i);
    const geometry::Point2 end = world_T_laser * geometry::Point2{r * std::cos(a), r * std::sin(a)};
    const bool on_robot = std::any_of(near.begin(), near.end(), [&](const geometry::Point2& o) {
      return (end - o).SquaredNorm() < r2;
    });
    if (!on_robot) continue;
    if (!masked) masked = std::make_shared<scan::LaserScan>(*scan);
    masked->ranges_m[i] = std::numeric_limits<float>::quiet_NaN();
  }
  return masked ? std::shared_ptr<const scan::LaserScan>(std::move(masked)) : scan;
}

}  // namespace manifold::station

#include "station/live_map.h"

#include <cmath>

#include "grid/ray_insertion.h"
#include "station/team_mask.h"

namespace manifold::station {

namespace {

bool Moved(const geometry::SE2& a, const geometry::SE2& b) {
  constexpr double kMoveM = 0.01, kMoveRad = 0.002;
  return (a.translation() - b.translation()).Norm() > kMoveM ||
         std::abs(geometry::AngleDiff(a.theta(), b.theta())) > kMoveRad;
}

}  // namespace

LiveMap::LiveMap(const grid::GridOptions& options) : options_(options), grid_(options) {}

void LiveMap::Insert(const scan::LaserScan& scan, const geometry::SE2& world_T_robot) {
  if (Status st = grid::InsertScan(grid_, scan, world_T_robot); !st) {
    ++scans_refused_;
    last_error_ = st.error().Message();
  }
}

bool LiveMap::Update(const graph::GraphData& data,
                     const std::vector<std::pair<RobotId, geometry::Point2>>& robots_now) {
  if (any_ && data.version() == version_) return false;
  any_ = true;
  version_ = data.version();
  bool moved = false;
  data.ForEachNode([&](const graph::Node& n) {
    const auto it = inserted_.find(n.id);
    if (it != inserted_.end() && Moved(it->second.pose, n.world_T_node)) moved = true;
  });
  if (moved) {
    grid_ = grid::OccupancyGrid(options_);
    ++full_renders_;
  }
  bool changed = moved;
  data.ForEachNode([&](const graph::Node& n) {
    if (!n.scan) return;
    auto it = inserted_.find(n.id);
    if (it != inserted_.end()) {
      if (!moved) return;
      it->second.pose = n.world_T_node;  // render again at the new pose, same masked scan
      Insert(*it->second.scan, n.world_T_node);
      return;
    }
    std::vector<geometry::Point2> others;
    for (const auto& [robot, p] : robots_now) {
      if (robot != n.id.robot) others.push_back(p);
    }
    auto scan = MaskTeammates(n.scan, n.world_T_node, others);
    Insert(*scan, n.world_T_node);
    inserted_.emplace(n.id, Inserted{n.world_T_node, std::move(scan)});
    changed = true;
  });
  return changed;
}

}  // namespace manifold::station

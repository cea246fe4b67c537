// The simulated world: a static occupancy map (from a ROS map_server image) with start poses,
// RFID tags and victims, all in the REP-103 world frame (x right, y up, yaw counter-clockwise).
// Ray casting is the exact grid traversal of Amanatides and Woo, "A Fast Voxel Traversal
// Algorithm for Ray Tracing" (Eurographics 1987): every cell the ray crosses is visited once.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "geometry/se2.h"

namespace manifold::sim {

// A static grid of blocked / free cells. Column c, row r covers world
// [origin.x + c*res, origin.x + (c+1)*res) x [origin.y + r*res, origin.y + (r+1)*res):
// row 0 is the BOTTOM row (the image's last row). Occupied and unknown cells are both blocked.
class OccupancyMap {
 public:
  OccupancyMap() = default;
  // All cells free.
  OccupancyMap(int width, int height, double resolution_m, geometry::Point2 origin);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution_m() const { return resolution_m_; }
  geometry::Point2 origin() const { return origin_; }
  // World extent: [origin, origin + size).
  double width_m() const { return width_ * resolution_m_; }
  double height_m() const { return height_ * resolution_m_; }

  void SetBlocked(int col, int row, bool blocked);
  // Outside the map counts as blocked.
  bool Blocked(int col, int row) const {
    if (col < 0 || row < 0 || col >= width_ || row >= height_) return true;
    return cells_[static_cast<std::size_t>(row) * width_ + col] != 0;
  }
  bool Inside(double x, double y) const;
  // The cell holding a world point (may be outside the map).
  int Col(double x) const;
  int Row(double y) const;

  // True when (x, y) lies in a blocked cell or outside the map.
  bool Occupied(double x, double y) const { return Blocked(Col(x), Row(y)); }
  // Distance from `from` along direction angle_rad to the boundary of the first blocked cell,
  // or max_range_m when none is met within it (a ray that leaves the map has no echo).
  // A ray starting in a blocked cell returns 0.
  double CastRay(geometry::Point2 from, double angle_rad, double max_range_m) const;
  // True when no blocked cell lies on the segment a-b (the cells holding a and b included).
  bool LineOfSight(geometry::Point2 a, geometry::Point2 b) const;
  // True when a disc intersects a blocked cell (or leaves the map).
  bool DiscCollides(geometry::Point2 centre, double radius_m) const;
  // Number of blocked cells.
  std::size_t CountBlocked() const;

 private:
  int width_ = 0;
  int height_ = 0;
  double resolution_m_ = 0.05;
  geometry::Point2 origin_;
  std::vector<std::uint8_t> cells_;  // row-major, row 0 at the bottom; 1 = blocked
};

struct StartPose {
  std::string tag;  // e.g. "Start1"
  geometry::SE2 pose;
  double z_m = 0.0;  // height of the PlayerStart above the floor (NFO StartPoses z = -z_m)
};

struct RfidTag {
  std::int64_t id = 0;
  geometry::Point2 position;
};

struct Victim {
  std::int64_t id = 0;
  std::string name;  // "Victim3"
  geometry::Point2 position;
  std::string status = "alive";  // as sent in VictRFID {Status}
};

struct World {
  std::string name;  // the Level name sent in NFO
  OccupancyMap map;
  std::vector<StartPose> start_poses;
  std::vector<RfidTag> rfid_tags;
  std::vector<Victim> victims;

  // The start pose with this tag (case-insensitive), or nullptr.
  const StartPose* FindStart(const std::string& tag) const;
  double resolution_m() const { return map.resolution_m(); }
  bool Occupied(double x, double y) const { return map.Occupied(x, y); }
  double CastRay(geometry::Point2 from, double angle_rad, double max_range_m) const {
    return map.CastRay(from, angle_rad, max_range_m);
  }
  bool LineOfSight(geometry::Point2 a, geometry::Point2 b) const { return map.LineOfSight(a, b); }
};

}  // namespace manifold::sim

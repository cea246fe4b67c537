// Where every robot of a mission is, as its SLAM last estimated it: shared by the robots' tracks
// (robot_tracks.h), each of which publishes its robot's position after each scan and, before
// matching a scan, takes the positions of the others to mask them out of it (team_mask.h).
// Teammates are the only moving things in a scan: at a crowded start, robots 1 m apart that
// drive off along a corridor dragged a still robot's match with them (a live maps/large run had
// Robot3 0.87 m off within 5 s). The live station's SLAM threads share one board; a replay
// feeds its robots in the log's order, so the board, and the masks, are the same every time.
// Thread-safe.
#pragma once

#include <map>
#include <mutex>
#include <vector>

#include "common/ids.h"
#include "geometry/se2.h"

namespace manifold::station {

class TeamBoard {
 public:
  // The robot's latest position (world frame) at time_s; an earlier report than the one held is
  // ignored.
  void Publish(RobotId robot, double time_s, geometry::Point2 world_p);
  // The robot starts a new track (respawned elsewhere): its last position says nothing any
  // more. (A robot that stops reporting drops out by itself: Others wants recent reports.)
  void Withdraw(RobotId robot);
  // The latest positions of the robots but `self` reported within max_dt_s of time_s: older
  // ones may have moved by more than a mask covers.
  std::vector<geometry::Point2> Others(RobotId self, double time_s, double max_dt_s) const;

 private:
  struct Entry {
    double time_s;
    geometry::Point2 world_p;
  };
  mutable std::mutex mu_;
  std::map<RobotId, Entry> latest_;
};

}  // namespace manifold::station

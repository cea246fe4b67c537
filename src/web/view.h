// The operator's live view (issue 16): everything the web page shows of a mission or a replay,
// as plain values the station fills in and hands to web::Server::Publish() at 1-2 Hz. Nothing
// here knows about threads or sockets. Large parts are shared, not copied: the map and each
// robot's latest scan travel as shared_ptr<const ...>, so publishing costs the station a few
// small copies, and the server notices an unchanged map by its revision.
//
// Frame: REP-103 world frame (x right, y up, yaw counter-clockwise), metres, radians, seconds.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/ids.h"
#include "geometry/se2.h"
#include "scan/laser_scan.h"
#include "web/map_image.h"

namespace manifold::web {

enum class RobotState : std::uint8_t {
  kStarting,         // connected, no map or plan yet
  kExploring,        // choosing or reaching frontiers on its own
  kGoingToFrontier,  // on its way to a frontier
  kGoingToGoal,      // on its way to a point the operator chose
  kRecovering,       // backing out of a blocked spot
  kPaused,           // stopped by the operator
  kLost,             // connection lost, reconnecting
  kDisconnected,     // gone for good
  kDone,             // nothing left to explore
};

// "exploring", "going to frontier", ... as the page shows them (and the JSON carries them).
const char* ToString(RobotState state);

struct RobotView {
  std::string name;  // unique within a view; actions name robots by it
  RobotState state = RobotState::kStarting;
  std::string detail;  // free text beside the state, e.g. "frontier 3", "scanning"
  std::optional<geometry::SE2> world_T_robot;
  std::vector<geometry::Point2> trail_world;  // oldest first; the encoder thins it
  std::optional<geometry::Point2> goal_world;
  double slam_lag_s = 0.0;        // receipt -> processed, latest
  std::size_t queue_depth = 0;    // events waiting for the SLAM thread
  double last_scan_age_s = -1.0;  // < 0: no scan yet
  std::size_t nodes = 0;
  double distance_m = 0.0;
  std::size_t scans_dropped = 0;
  int component = -1;  // index into View::components; -1 = none
  // The latest scan (laser frame, mounted by its robot_T_laser), taken at world_T_robot. It is
  // sent only to viewers that selected this robot.
  std::shared_ptr<const scan::LaserScan> scan;
};

struct LandmarkView {
  LandmarkId id;      // RFID tag or victim
  std::string label;  // tag id or victim name
  geometry::Point2 world_p;
};

struct FrontierView {
  geometry::Point2 world_p;  // where a robot would go
  double size_m = 0.0;       // length of the frontier
};

// A loop-closing or merging link, as accepted: between the poses of its two nodes.
struct ClosureView {
  geometry::Point2 from_world;
  geometry::Point2 to_world;
  std::string kind;  // "rfid", "victim", "scan", ...
};

struct ComponentView {
  std::vector<std::string> robots;  // robot names whose tracks it holds
  std::size_t nodes = 0;
};

struct View {
  std::string title;             // e.g. "office-4 mission", "replay of session.log"
  std::string mode = "mission";  // "mission" or "replay"
  double clock_s = 0.0;          // mission (sim) time elapsed
  double time_left_s = -1.0;     // < 0: no limit
  double replay_speed = 0.0;     // replay only; 0 = as fast as the CPU allows
  bool ended = false;            // the mission stopped; the outputs are written
  std::vector<RobotView> robots;
  std::vector<LandmarkView> landmarks;
  std::vector<FrontierView> frontiers;
  std::vector<ClosureView> closures;  // the encoder keeps the newest when there are many
  std::vector<ComponentView> components;
  // The map. The server encodes and sends it again only when map->revision differs from the
  // last one it encoded: keep the revision while the cells are unchanged, change it when they
  // change (any values; sharing one MapImage between views costs nothing).
  std::shared_ptr<const MapImage> map;
};

}  // namespace manifold::web

// The operator's view (web/view.h) of a mission or a replay, built on the control thread from
// what it already holds: a frame per robot it fills in, the graph snapshot, the live map and the
// planner's frontiers. The builder keeps what outlives one view: each robot's trail (a point
// every trail_spacing_m, a fresh trail for each new session) and the map image, made again from
// the live map only when the map changed and at most every map_period_s (2-3 ms each), cut to
// the known cells and a margin (the live map's grid grows in large steps: the page fits the map
// it gets into its pane, so unknown borders would only shrink it). Nothing
// here waits for a SLAM thread: every input is a copy or a snapshot. Single-threaded.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/ids.h"
#include "exploration/frontier.h"
#include "graph/graph_data.h"
#include "station/live_map.h"
#include "web/view.h"

namespace manifold::station {

struct ViewBuilderOptions {
  double map_period_s = 1.0;            // wall seconds between map images, at least
  double map_margin_m = 1.0;            // unknown kept around the known cells (the rest is cut)
  double trail_spacing_m = 0.1;         // trail points at least this far apart
  std::size_t max_trail_points = 4000;  // per robot; beyond, every other point is dropped
};

// One robot as the caller sees it now; the builder adds its state, trail and component.
struct RobotFrame {
  // name, world_T_robot, goal_world, slam_lag_s, queue_depth, last_scan_age_s, nodes,
  // distance_m, scans_dropped, scan; state, detail, trail and component are the builder's.
  web::RobotView view;
  RobotId id;
  std::string planner_state;  // the planner's words ("going to frontier 3"); "" before any
  std::string note;           // exploration::RobotCommand::note
  bool lost = false;          // its connection ended; reconnecting
  bool gone = false;          // lost for good
  int session = 0;            // a new session (a respawn) starts a new trail
};

struct ViewFrame {
  std::string title;
  std::string mode = "mission";  // or "replay"
  double clock_s = 0.0;
  double time_left_s = -1.0;
  double replay_speed = 0.0;
  bool ended = false;
  std::vector<RobotFrame> robots;
  const graph::GraphData* graph = nullptr;  // landmarks, components, closures; may be null
  const LiveMap* map = nullptr;             // may be null: no map
  const std::vector<exploration::Frontier>* frontiers = nullptr;
  // Loop closures accepted on a copy of the graph (the autosaves' loop closing): shown between
  // their nodes' poses in `graph`, beside the closure links `graph` holds itself.
  std::vector<graph::Link> closures;
};

// The page's state of a robot and the detail beside it, from its frame: gone -> disconnected,
// lost -> lost, else the planner's words ("going to frontier 3" -> going to frontier, detail
// "frontier 3"; "scanning" -> exploring, detail "scanning"; ...), the note appended to the detail.
web::RobotState RobotStateOf(const RobotFrame& robot, std::string* detail);

class ViewBuilder {
 public:
  explicit ViewBuilder(ViewBuilderOptions options = {});

  // Adds robot `index`'s pose to its trail (Build() does it too; call it more often for finer
  // trails).
  void Track(std::size_t index, const std::optional<geometry::SE2>& world_T_robot, int session);
  // The view of `frame` at wall time now_s (for the map's period).
  web::View Build(const ViewFrame& frame, double now_s);

  std::uint64_t maps_made() const { return map_revision_; }

 private:
  void UpdateMap(const LiveMap& map, double now_s);

  ViewBuilderOptions options_;
  struct Trail {
    std::vector<geometry::Point2> points;
    int session = -1;
  };
  std::vector<Trail> trails_;
  std::shared_ptr<const web::MapImage> map_;
  std::pair<std::size_t, std::size_t> map_key_{0, 0};  // nodes inserted, full renders
  std::uint64_t map_revision_ = 0;
  double last_map_s_ = -1e300;
};

}  // namespace manifold::station

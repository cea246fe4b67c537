// The operator's live view wired into a mission's control loop (issue 16). At every step the
// loop hands it the actions the web server queued: each is recorded in the session log and
// applied (operator_actions.h). Every view_period_s (wall) it builds a view of the mission from
// the loop's own copies (the robots' statuses, the graph snapshot, the live map, the planner's
// commands and frontiers; view_builder.h) and publishes it: no SLAM thread ever waits for it.
// Control thread only.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "graph/graph_data.h"
#include "station/exploration_control.h"
#include "station/live_robot.h"
#include "station/operator_actions.h"
#include "station/operator_view.h"
#include "station/reconnection.h"
#include "station/session_recorder.h"
#include "station/tag_drop.h"
#include "station/view_builder.h"

namespace manifold::station {

// Where the mission is, for the view.
struct MissionMoment {
  double wall_s = 0.0;        // the mission clock (for the view period)
  double clock_s = 0.0;       // sim seconds since the first sensor reading
  double time_left_s = -1.0;  // sim seconds until the duration; < 0: none
  double session_s = 0.0;     // the session log's clock (scan receipt times are on it)
  bool ended = false;
};

class MissionWeb {
 public:
  // `view` may be null: then every call does nothing. The vectors are the control loop's,
  // indexed alike, and outlive this object.
  MissionWeb(OperatorView* view, std::string title, std::vector<std::unique_ptr<LiveRobot>>& robots,
             std::vector<RobotLife>& life, std::vector<TagDropState>& drops,
             const std::vector<LiveRobotStatus>& statuses);

  // Records and applies the actions queued since the last call (none before `control` exists:
  // they wait). Status lines say what each did.
  OperatorRequests ApplyActions(ExplorationControl* control, SessionRecorder& recorder,
                                const std::function<void(const std::string&)>& status);
  // Adds the robots' latest poses to their trails (every refresh of the statuses).
  void Track();
  // Whether view_period_s has passed since the last view (false without a view).
  bool Due(double wall_s) const;
  // Publishes a view; the ended one waits briefly for it to reach the viewers.
  void Publish(const MissionMoment& moment, const ExplorationControl* control,
               const graph::GraphData& graph, const std::vector<graph::Link>& closures);

 private:
  std::vector<RobotFrame> Frames(const MissionMoment& moment,
                                 const ExplorationControl* control) const;

  OperatorView* view_;
  std::string title_;
  std::vector<std::unique_ptr<LiveRobot>>& robots_;
  std::vector<RobotLife>& life_;
  std::vector<TagDropState>& drops_;
  const std::vector<LiveRobotStatus>& statuses_;
  ViewBuilder builder_;
  double last_publish_s_ = -1e300;
};

}  // namespace manifold::station

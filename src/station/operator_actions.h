// The operator's actions (issue 16, web/action.h) as a mission applies them, and their record in
// the session log.
//
// Applying (control thread): pause holds the robot in the planner and sends it one stop DRIVE
// (no planner command follows until resume); resume releases it; goto sends it to the point
// (exploration::ExplorationPlanner::SetOperatorGoal, which also releases it); drop_tag releases
// an RFID tag now (counted by the drop policy like its own drops); end_mission and export are
// requests the mission carries out (stop and write the outputs; write them now).
//
// Recording: each action is a comment line of the session log, written before the lines it
// causes: "# operator <time_s> <web::FormatAction>" ("# operator 12.500000 goto Robot1 1.5 -2").
// The replay's reader skips comments, and what an action did on the wire (the DRIVEs, the
// release) is recorded as sent lines anyway, so a replay of a mission with actions stays exact.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "common/result.h"
#include "station/exploration_control.h"
#include "station/live_robot.h"
#include "station/reconnection.h"
#include "station/tag_drop.h"
#include "web/action.h"

namespace manifold::station {

// The text of the comment (without "# "), time on the session clock.
std::string FormatActionRecord(double time_s, const web::Action& action);

struct RecordedAction {
  double time_s = 0.0;
  web::Action action;
};
// Reads FormatActionRecord's text (with or without the leading "# "); an Error for anything
// else, e.g. another comment.
Result<RecordedAction> ParseActionRecord(std::string_view comment);
// Every action recorded in a session log, in order; an Error when the file cannot be read.
Result<std::vector<RecordedAction>> ReadSessionActions(const std::string& session_log_path);

// What the control loop lends an action, all indexed like `robots`.
struct OperatorTargets {
  std::vector<std::unique_ptr<LiveRobot>>& robots;
  std::vector<RobotLife>& life;
  std::vector<TagDropState>& drops;
  const std::vector<LiveRobotStatus>& statuses;
  ExplorationControl& control;
};

// What the mission is asked to do beyond the robots.
struct OperatorRequests {
  bool end_mission = false;
  bool export_now = false;
};

// Applies one action. Errors: no robot of that name, or the robot has no session to send to
// (the hold or goal is kept all the same).
Status ApplyOperatorAction(const web::Action& action, OperatorTargets& targets,
                           OperatorRequests* requests);

}  // namespace manifold::station

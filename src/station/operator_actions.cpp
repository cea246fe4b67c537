#include "station/operator_actions.h"

#include <cstdio>

#include "io/line_reader.h"
#include "usarsim/messages.h"

namespace manifold::station {

namespace {

constexpr std::string_view kTag = "operator ";

std::optional<std::size_t> RobotIndex(const std::vector<std::unique_ptr<LiveRobot>>& robots,
                                      const std::string& name) {
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (robots[i]->spawn().name == name) return i;
  }
  return std::nullopt;
}

// The release request the tag-drop policy sends too.
usarsim::Set ReleaseTag() { return usarsim::Set{"RFIDReleaser", "Gun", "Release", std::nullopt}; }

}  // namespace

std::string FormatActionRecord(double time_s, const web::Action& action) {
  char time[32];
  std::snprintf(time, sizeof time, "%.6f", time_s);
  return std::string(kTag) + time + " " + web::FormatAction(action);
}

Result<RecordedAction> ParseActionRecord(std::string_view comment) {
  if (comment.rfind("# ", 0) == 0) comment.remove_prefix(2);
  if (comment.rfind(kTag, 0) != 0) return Error{"not an operator action", std::string(comment)};
  comment.remove_prefix(kTag.size());
  const std::size_t space = comment.find(' ');
  const auto time = io::ParseDouble(comment.substr(0, space));
  if (space == std::string_view::npos || !time) {
    return Error{"expected 'operator <time_s> <action>'", std::string(comment)};
  }
  auto action = web::ParseActionLine(comment.substr(space + 1));
  if (!action) return action.error();
  return RecordedAction{*time, *action};
}

Result<std::vector<RecordedAction>> ReadSessionActions(const std::string& path) {
  auto lines = io::LineReader::Open(path);
  if (!lines) return lines.error();
  std::vector<RecordedAction> out;
  while (auto line = lines->Next()) {
    if (line->rfind("# operator ", 0) != 0) continue;
    if (auto action = ParseActionRecord(*line)) out.push_back(*action);
  }
  if (lines->error()) return *lines->error();
  return out;
}

Status ApplyOperatorAction(const web::Action& action, OperatorTargets& t,
                           OperatorRequests* requests) {
  using web::ActionKind;
  if (action.kind == ActionKind::kEndMission) {
    requests->end_mission = true;
    return OkStatus();
  }
  if (action.kind == ActionKind::kExport) {
    requests->export_now = true;
    return OkStatus();
  }
  const auto index = RobotIndex(t.robots, action.robot);
  if (!index) return Error{"no robot named '" + action.robot + "'", "operator"};
  const std::size_t i = *index;
  LiveRobot& robot = *t.robots[i];
  switch (action.kind) {
    case ActionKind::kPause:
      t.control.Hold(i, true);
      t.life[i].state = "paused";
      return robot.Send(usarsim::Drive{});
    case ActionKind::kResume:
      t.control.Hold(i, false);
      return OkStatus();
    case ActionKind::kGoTo:
      t.control.SendTo(i, action.target_world);
      return OkStatus();
    case ActionKind::kDropTag: {
      if (Status st = robot.Send(ReleaseTag()); !st) return st;
      NoteTagDropped(t.drops[i], t.statuses[i].mapping.distance_m);
      return OkStatus();
    }
    default:
      return Error{"unexpected action", "operator"};
  }
}

}  // namespace manifold::station

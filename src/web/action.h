// What the operator can do from the page (issue 16), and the messages a viewer may send, parsed
// and checked by pure functions. The server calls the station's action sink only with an action
// that passed ParseClientMessage(), the token check and ValidateAction().
//
// Viewer -> server (text messages, JSON objects):
//   {"type":"action","id":N,"token":"...","action":"pause"|"resume"|"goto"|"drop_tag"|
//    "end_mission"|"export","robot":"Robot1","x":1.5,"y":-2.0}   (robot for the first four;
//    x, y in world metres for goto)
//   {"type":"select","robot":"Robot1"}       the robot whose scans this viewer wants ("" = none)
//   {"type":"page_error","message":"..."}    the page's own error log, reported to the server
// Server -> viewer: {"type":"reply","id":N,"ok":true|false,"error":"..."} for each action.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "common/result.h"
#include "geometry/se2.h"

namespace manifold::web {

enum class ActionKind : std::uint8_t { kPause, kResume, kGoTo, kDropTag, kEndMission, kExport };

// "pause", "resume", "goto", "drop_tag", "end_mission", "export".
const char* ToString(ActionKind kind);
bool NeedsRobot(ActionKind kind);

struct Action {
  ActionKind kind = ActionKind::kPause;
  std::string robot;              // empty for end_mission and export
  geometry::Point2 target_world;  // goto only
};

struct ActionRequest {
  std::uint64_t id = 0;  // echoed in the reply
  std::string token;
  Action action;
};
struct SelectRequest {
  std::string robot;
};
struct PageErrorReport {
  std::string message;
};
using ClientMessage = std::variant<ActionRequest, SelectRequest, PageErrorReport>;

// Parses one viewer message. Errors: not JSON, not an object, unknown type or action, a field
// missing or of the wrong type, a non-finite or absurd coordinate (|x|, |y| > 1e6 m).
Result<ClientMessage> ParseClientMessage(std::string_view text);

// The action names a robot of `robots` where it needs one (and none where it needs none).
Status ValidateAction(const Action& action, const std::vector<std::string>& robots);

std::string EncodeReply(std::uint64_t id, const Status& status);

// One line for a log (session.log): "pause Robot1", "goto Robot1 1.5 -2", "end_mission", ...
// ParseActionLine() reads it back (coordinates to 1e-6 m). Robot names are single words, as
// USARSim's INIT {Name ...} takes them.
std::string FormatAction(const Action& action);
Result<Action> ParseActionLine(std::string_view line);

}  // namespace manifold::web

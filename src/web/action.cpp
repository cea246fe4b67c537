#include "web/action.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <sstream>

#include "web/json_reader.h"
#include "web/json_writer.h"

namespace manifold::web {

namespace {

constexpr double kMaxCoordinateM = 1e6;
constexpr std::array<ActionKind, 6> kAllKinds = {ActionKind::kPause,      ActionKind::kResume,
                                                 ActionKind::kGoTo,       ActionKind::kDropTag,
                                                 ActionKind::kEndMission, ActionKind::kExport};

Result<ActionKind> KindFromName(std::string_view name) {
  for (ActionKind k : kAllKinds) {
    if (name == ToString(k)) return k;
  }
  return Error{"unknown action '" + std::string(name) + "'", "action"};
}

Result<double> Coordinate(const JsonValue& message, const char* key) {
  const JsonValue* v = message.Find(key);
  if (v == nullptr || v->number() == nullptr) {
    return Error{std::string("'") + key + "' must be a number", "goto"};
  }
  const double x = *v->number();
  if (!std::isfinite(x) || std::fabs(x) > kMaxCoordinateM) {
    return Error{std::string("'") + key + "' is out of range", "goto"};
  }
  return x;
}

// A string member, or "" when absent; an error when present with another type.
Result<std::string> OptionalString(const JsonValue& message, const char* key) {
  const JsonValue* v = message.Find(key);
  if (v == nullptr || v->is_null()) return std::string();
  if (v->string() == nullptr)
    return Error{std::string("'") + key + "' must be a string", "message"};
  return *v->string();
}

Result<ClientMessage> ParseAction(const JsonValue& message) {
  ActionRequest request;
  if (const JsonValue* id = message.Find("id"); id != nullptr) {
    const double* n = id->number();
    if (n == nullptr || *n < 0 || *n > 9e15 || std::floor(*n) != *n) {
      return Error{"'id' must be a non-negative integer", "action"};
    }
    request.id = static_cast<std::uint64_t>(*n);
  }
  auto token = OptionalString(message, "token");
  auto robot = OptionalString(message, "robot");
  auto name = OptionalString(message, "action");
  if (!token) return token.error();
  if (!robot) return robot.error();
  if (!name) return name.error();
  auto kind = KindFromName(*name);
  if (!kind) return kind.error();
  request.token = std::move(*token);
  request.action.kind = *kind;
  request.action.robot = std::move(*robot);
  if (*kind == ActionKind::kGoTo) {
    auto x = Coordinate(message, "x");
    if (!x) return x.error();
    auto y = Coordinate(message, "y");
    if (!y) return y.error();
    request.action.target_world = {*x, *y};
  }
  return ClientMessage(std::move(request));
}

}  // namespace

const char* ToString(ActionKind kind) {
  switch (kind) {
    case ActionKind::kPause:
      return "pause";
    case ActionKind::kResume:
      return "resume";
    case ActionKind::kGoTo:
      return "goto";
    case ActionKind::kDropTag:
      return "drop_tag";
    case ActionKind::kEndMission:
      return "end_mission";
    case ActionKind::kExport:
      return "export";
  }
  return "unknown";
}

bool NeedsRobot(ActionKind kind) {
  return kind != ActionKind::kEndMission && kind != ActionKind::kExport;
}

Result<ClientMessage> ParseClientMessage(std::string_view text) {
  auto parsed = ParseJson(text);
  if (!parsed) return parsed.error();
  const JsonValue& message = *parsed;
  if (message.object() == nullptr) return Error{"a message must be a JSON object", "message"};
  auto type = OptionalString(message, "type");
  if (!type) return type.error();
  if (*type == "action") return ParseAction(message);
  if (*type == "select") {
    auto robot = OptionalString(message, "robot");
    if (!robot) return robot.error();
    return ClientMessage(SelectRequest{std::move(*robot)});
  }
  if (*type == "page_error") {
    auto text_field = OptionalString(message, "message");
    if (!text_field) return text_field.error();
    return ClientMessage(PageErrorReport{std::move(*text_field)});
  }
  return Error{"unknown message type '" + *type + "'", "message"};
}

Status ValidateAction(const Action& action, const std::vector<std::string>& robots) {
  const std::string where = ToString(action.kind);
  if (!NeedsRobot(action.kind)) {
    if (!action.robot.empty()) return Error{"takes no robot", where};
    return OkStatus();
  }
  if (action.robot.empty()) return Error{"needs a robot", where};
  if (std::find(robots.begin(), robots.end(), action.robot) == robots.end()) {
    return Error{"no robot named '" + action.robot + "'", where};
  }
  if (action.kind == ActionKind::kGoTo &&
      (!std::isfinite(action.target_world.x) || !std::isfinite(action.target_world.y) ||
       std::fabs(action.target_world.x) > kMaxCoordinateM ||
       std::fabs(action.target_world.y) > kMaxCoordinateM)) {
    return Error{"target out of range", where};
  }
  return OkStatus();
}

std::string EncodeReply(std::uint64_t id, const Status& status) {
  std::string out = "{\"type\":\"reply\",\"id\":";
  AppendJsonInt(&out, static_cast<long long>(id));
  out.append(status.ok() ? ",\"ok\":true" : ",\"ok\":false,\"error\":");
  if (!status.ok()) AppendJsonString(&out, status.error().Message());
  out.push_back('}');
  return out;
}

std::string FormatAction(const Action& action) {
  std::string line = ToString(action.kind);
  if (NeedsRobot(action.kind)) line += " " + action.robot;
  if (action.kind == ActionKind::kGoTo) {
    line.push_back(' ');
    AppendJsonNumber(&line, action.target_world.x, 6);
    line.push_back(' ');
    AppendJsonNumber(&line, action.target_world.y, 6);
  }
  return line;
}

Result<Action> ParseActionLine(std::string_view line) {
  std::istringstream in{std::string(line)};
  std::string name, extra;
  in >> name;
  auto kind = KindFromName(name);
  if (!kind) return kind.error();
  Action action;
  action.kind = *kind;
  if (NeedsRobot(*kind) && !(in >> action.robot)) return Error{"needs a robot", name};
  if (*kind == ActionKind::kGoTo) {
    std::string x, y;
    in >> x >> y;
    const auto px = std::from_chars(x.data(), x.data() + x.size(), action.target_world.x);
    const auto py = std::from_chars(y.data(), y.data() + y.size(), action.target_world.y);
    if (x.empty() || y.empty() || px.ec != std::errc() || py.ec != std::errc() ||
        px.ptr != x.data() + x.size() || py.ptr != y.data() + y.size()) {
      return Error{"needs x and y", name};
    }
  }
  if (in >> extra) return Error{"unexpected '" + extra + "'", name};
  return action;
}

}  // namespace manifold::web

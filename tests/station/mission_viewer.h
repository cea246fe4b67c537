// A viewer of a live mission's web view for the tests: the tests' own WebSocket client
// (tests/web/ws_client.h) reading the station's views (web/view_json.h) and sending actions
// with the operator's token. Blocking, every call within its timeout.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "geometry/se2.h"
#include "web/json_reader.h"
#include "ws_client.h"

namespace manifold::testing {

using namespace std::chrono_literals;

struct SeenRobot {
  std::string name, state, detail;
  std::optional<geometry::SE2> pose;
  std::optional<geometry::Point2> goal;
  std::vector<geometry::Point2> trail;
};

struct SeenView {
  double clock_s = 0.0;
  double time_left_s = 0.0;
  bool ended = false;
  bool has_map = false;
  std::size_t landmarks = 0, components = 0;
  std::vector<SeenRobot> robots;
  const SeenRobot* Robot(const std::string& name) const {
    for (const auto& r : robots) {
      if (r.name == name) return &r;
    }
    return nullptr;
  }
};

inline double JsonNumber(const web::JsonValue* v, double otherwise = 0.0) {
  return v != nullptr && v->number() != nullptr ? *v->number() : otherwise;
}

inline std::vector<double> JsonNumbers(const web::JsonValue* v) {
  std::vector<double> out;
  if (v == nullptr || v->array() == nullptr) return out;
  for (const auto& e : *v->array()) out.push_back(JsonNumber(&e));
  return out;
}

inline std::optional<SeenView> ParseView(const web::JsonValue& json) {
  const web::JsonValue* robots = json.Find("robots");
  if (robots == nullptr || robots->array() == nullptr) return std::nullopt;
  SeenView v;
  v.clock_s = JsonNumber(json.Find("clock_s"));
  v.time_left_s = JsonNumber(json.Find("time_left_s"));
  const web::JsonValue* ended = json.Find("ended");
  v.ended = ended != nullptr && ended->bool_value() != nullptr && *ended->bool_value();
  const web::JsonValue* map = json.Find("map");
  v.has_map = map != nullptr && !map->is_null();
  if (const auto* l = json.Find("landmarks"); l && l->array()) v.landmarks = l->array()->size();
  if (const auto* c = json.Find("components"); c && c->array()) v.components = c->array()->size();
  for (const auto& r : *robots->array()) {
    SeenRobot seen;
    if (const auto* n = r.Find("name"); n && n->string()) seen.name = *n->string();
    if (const auto* s = r.Find("state"); s && s->string()) seen.state = *s->string();
    if (const auto* d = r.Find("detail"); d && d->string()) seen.detail = *d->string();
    const auto pose = JsonNumbers(r.Find("pose"));
    if (pose.size() == 3) seen.pose = geometry::SE2(pose[0], pose[1], pose[2]);
    const auto goal = JsonNumbers(r.Find("goal"));
    if (goal.size() == 2) seen.goal = geometry::Point2{goal[0], goal[1]};
    const auto trail = JsonNumbers(r.Find("trail"));
    for (std::size_t k = 0; k + 1 < trail.size(); k += 2)
      seen.trail.push_back({trail[k], trail[k + 1]});
    v.robots.push_back(std::move(seen));
  }
  return v;
}

// One operator viewer: views in order, action replies kept by id.
class MissionViewer {
 public:
  bool Connect(std::uint16_t port, const std::string& token) {
    return client_.Connect(port, "/ws?token=" + token);
  }
  // The next view (replies and maps read meanwhile are kept); nullopt on timeout or close.
  std::optional<SeenView> NextView(std::chrono::milliseconds timeout = 5000ms) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      auto m = client_.Read(std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now()));
      if (!m) return std::nullopt;
      if (m->binary) {
        ++maps_;
        continue;
      }
      auto json = web::ParseJson(m->data);
      EXPECT_TRUE(json.ok()) << m->data.substr(0, 200);
      if (!json.ok()) continue;
      const web::JsonValue* type = json->Find("type");
      const std::string t = type && type->string() ? *type->string() : "";
      if (t == "reply") {
        const auto* ok = json->Find("ok");
        const auto* error = json->Find("error");
        replies_[static_cast<std::uint64_t>(JsonNumber(json->Find("id")))] =
            ok && ok->bool_value() && *ok->bool_value()
                ? ""
                : (error && error->string() ? *error->string() : "refused");
      } else if (t == "view") {
        ++views_;
        return ParseView(*json);
      }
    }
    return std::nullopt;
  }
  // Sends an action; its id (the reply comes among the views).
  std::uint64_t Act(const std::string& token, const std::string& action,
                    const std::string& robot = "", std::optional<geometry::Point2> target = {}) {
    const std::uint64_t id = next_id_++;
    std::string text = "{\"type\":\"action\",\"id\":" + std::to_string(id) + ",\"token\":\"" +
                       token + "\",\"action\":\"" + action + "\"";
    if (!robot.empty()) text += ",\"robot\":\"" + robot + "\"";
    if (target) {
      text += ",\"x\":" + std::to_string(target->x) + ",\"y\":" + std::to_string(target->y);
    }
    EXPECT_TRUE(client_.SendText(text + "}"));
    return id;
  }
  // The reply to action `id` once read: "" when it was accepted, else the error.
  std::optional<std::string> Reply(std::uint64_t id) const {
    const auto it = replies_.find(id);
    return it == replies_.end() ? std::nullopt : std::optional(it->second);
  }
  std::size_t views() const { return views_; }
  std::size_t maps() const { return maps_; }

 private:
  web::testing::WsClient client_;
  std::map<std::uint64_t, std::string> replies_;
  std::uint64_t next_id_ = 1;
  std::size_t views_ = 0, maps_ = 0;
};

}  // namespace manifold::testing

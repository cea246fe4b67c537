#include "web/action.h"

#include <gtest/gtest.h>

#include "web/json_reader.h"

namespace manifold::web {
namespace {

const std::vector<std::string> kRobots = {"Robot1", "Robot2"};

ActionRequest ParseAction(const std::string& text) {
  auto m = ParseClientMessage(text);
  EXPECT_TRUE(m.ok()) << text << ": " << (m.ok() ? "" : m.error().Message());
  if (!m.ok() || !std::holds_alternative<ActionRequest>(*m)) return {};
  return std::get<ActionRequest>(*m);
}

TEST(Action, ParsesEveryAction) {
  auto go = ParseAction(
      R"({"type":"action","id":7,"token":"t0k","action":"goto","robot":"Robot2","x":1.5,"y":-2})");
  EXPECT_EQ(go.id, 7u);
  EXPECT_EQ(go.token, "t0k");
  EXPECT_EQ(go.action.kind, ActionKind::kGoTo);
  EXPECT_EQ(go.action.robot, "Robot2");
  EXPECT_NEAR(go.action.target_world.x, 1.5, 1e-12);
  EXPECT_NEAR(go.action.target_world.y, -2.0, 1e-12);
  const struct {
    const char* name;
    ActionKind kind;
  } kinds[] = {{"pause", ActionKind::kPause},
               {"resume", ActionKind::kResume},
               {"drop_tag", ActionKind::kDropTag},
               {"end_mission", ActionKind::kEndMission},
               {"export", ActionKind::kExport}};
  for (const auto& k : kinds) {
    auto a = ParseAction(std::string(R"({"type":"action","action":")") + k.name + "\"}");
    EXPECT_EQ(a.action.kind, k.kind) << k.name;
    EXPECT_EQ(ToString(k.kind), std::string(k.name));
  }
}

TEST(Action, ParsesSelectAndPageErrors) {
  auto select = ParseClientMessage(R"({"type":"select","robot":"Robot1"})");
  ASSERT_TRUE(select.ok());
  EXPECT_EQ(std::get<SelectRequest>(*select).robot, "Robot1");
  auto none = ParseClientMessage(R"({"type":"select"})");
  ASSERT_TRUE(none.ok());
  EXPECT_EQ(std::get<SelectRequest>(*none).robot, "");
  auto error = ParseClientMessage(R"({"type":"page_error","message":"TypeError: x"})");
  ASSERT_TRUE(error.ok());
  EXPECT_EQ(std::get<PageErrorReport>(*error).message, "TypeError: x");
}

TEST(Action, RefusesMalformedMessages) {
  for (const char* bad :
       {"not json", "[1]", R"({"type":"nope"})", R"({"type":"action","action":"fly"})",
        R"({"type":"action","action":"goto","robot":"Robot1","x":1})",
        R"({"type":"action","action":"goto","robot":"Robot1","x":"1","y":2})",
        R"({"type":"action","action":"goto","robot":"Robot1","x":1e7,"y":2})",
        R"({"type":"action","action":"pause","robot":5})",
        R"({"type":"action","id":-1,"action":"pause"})",
        R"({"type":"action","id":1.5,"action":"pause"})", R"({"type":3})",
        R"({"type":"select","robot":[]})"}) {
    EXPECT_FALSE(ParseClientMessage(bad).ok()) << "accepted: " << bad;
  }
}

TEST(Action, ValidatesAgainstTheRobotsOfTheView) {
  EXPECT_TRUE(ValidateAction({ActionKind::kPause, "Robot1", {}}, kRobots).ok());
  EXPECT_TRUE(ValidateAction({ActionKind::kGoTo, "Robot2", {3.0, 4.0}}, kRobots).ok());
  EXPECT_TRUE(ValidateAction({ActionKind::kExport, "", {}}, kRobots).ok());
  EXPECT_FALSE(ValidateAction({ActionKind::kPause, "Robot9", {}}, kRobots).ok());
  EXPECT_FALSE(ValidateAction({ActionKind::kDropTag, "", {}}, kRobots).ok());
  EXPECT_FALSE(ValidateAction({ActionKind::kEndMission, "Robot1", {}}, kRobots).ok());
  EXPECT_FALSE(ValidateAction({ActionKind::kGoTo, "Robot1", {NAN, 0.0}}, kRobots).ok());
  EXPECT_FALSE(ValidateAction({ActionKind::kGoTo, "Robot1", {0.0, INFINITY}}, kRobots).ok());
  const Status unknown = ValidateAction({ActionKind::kResume, "R2D2", {}}, kRobots);
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().Message(), "resume: no robot named 'R2D2'");
}

TEST(Action, RepliesAreJson) {
  auto ok = ParseJson(EncodeReply(3, OkStatus()));
  ASSERT_TRUE(ok.ok());
  EXPECT_TRUE(*ok->Find("ok")->bool_value());
  EXPECT_NEAR(*ok->Find("id")->number(), 3, 1e-9);
  auto refused = ParseJson(EncodeReply(4, Error{"no \"robot\"", "pause"}));
  ASSERT_TRUE(refused.ok());
  EXPECT_FALSE(*refused->Find("ok")->bool_value());
  EXPECT_EQ(*refused->Find("error")->string(), "pause: no \"robot\"");
}

TEST(Action, LogLinesRoundTrip) {
  const Action actions[] = {{ActionKind::kPause, "Robot1", {}},
                            {ActionKind::kResume, "Robot1", {}},
                            {ActionKind::kGoTo, "Robot2", {1.234567, -0.000001}},
                            {ActionKind::kDropTag, "Robot2", {}},
                            {ActionKind::kEndMission, "", {}},
                            {ActionKind::kExport, "", {}}};
  for (const Action& a : actions) {
    const std::string line = FormatAction(a);
    auto back = ParseActionLine(line);
    ASSERT_TRUE(back.ok()) << line << ": " << back.error().Message();
    EXPECT_EQ(back->kind, a.kind) << line;
    EXPECT_EQ(back->robot, a.robot) << line;
    EXPECT_NEAR(back->target_world.x, a.target_world.x, 1e-6) << line;
    EXPECT_NEAR(back->target_world.y, a.target_world.y, 1e-6) << line;
  }
  EXPECT_EQ(FormatAction({ActionKind::kGoTo, "Robot2", {1.5, -2.0}}), "goto Robot2 1.5 -2");
  for (const char* bad : {"", "fly", "pause", "goto Robot1 1", "goto Robot1 x 2", "export now",
                          "goto Robot1 1 2 3"}) {
    EXPECT_FALSE(ParseActionLine(bad).ok()) << "accepted: " << bad;
  }
}

}  // namespace
}  // namespace manifold::web

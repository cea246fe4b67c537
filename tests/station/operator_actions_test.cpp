// The operator's actions in a mission: what each does to the robots, the planner and the tag
// drops (with the units' fake robots), and their record in the session log, read back.
#include "station/operator_actions.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "fake_robot.h"
#include "io/session_log.h"
#include "station/session_recorder.h"
#include "support/files.h"

namespace manifold::station {
namespace {

using testing::FakeRobot;
using web::Action;
using web::ActionKind;

struct Mission {
  std::vector<std::unique_ptr<LiveRobot>> robots;
  std::vector<RobotLife> life{2};
  std::vector<TagDropState> drops{2};
  std::vector<LiveRobotStatus> statuses{2};
  ExplorationControl control{2, exploration::ExplorerOptions{}, grid::GridOptions{}};
  OperatorTargets targets{robots, life, drops, statuses, control};
  Mission() {
    for (const char* name : {"Alpha", "Bravo"}) {
      auto r =
          std::make_unique<FakeRobot>(name, RobotId{static_cast<std::uint32_t>(robots.size())});
      EXPECT_TRUE(r->Connect().ok());
      robots.push_back(std::move(r));
    }
  }
  FakeRobot& robot(std::size_t i) { return static_cast<FakeRobot&>(*robots[i]); }
};

TEST(OperatorActions, PauseStopsTheRobotOnceAndHoldsItResumeReleasesIt) {
  Mission m;
  OperatorRequests requests;
  ASSERT_TRUE(ApplyOperatorAction({ActionKind::kPause, "Bravo", {}}, m.targets, &requests).ok());
  ASSERT_EQ(m.robot(1).sent.size(), 1u);
  const auto* drive = std::get_if<usarsim::Drive>(&m.robot(1).sent[0]);
  ASSERT_NE(drive, nullptr);
  EXPECT_NEAR(drive->left, 0.0, 1e-12);
  EXPECT_NEAR(drive->right, 0.0, 1e-12);
  EXPECT_TRUE(m.control.planner().held(1));
  EXPECT_FALSE(m.control.planner().held(0));
  EXPECT_EQ(m.life[1].state, "paused");
  EXPECT_TRUE(m.robot(0).sent.empty());
  ASSERT_TRUE(ApplyOperatorAction({ActionKind::kResume, "Bravo", {}}, m.targets, &requests).ok());
  EXPECT_FALSE(m.control.planner().held(1));
  EXPECT_EQ(m.robot(1).sent.size(), 1u);  // nothing sent: the planner drives it again
  EXPECT_FALSE(requests.end_mission || requests.export_now);
}

TEST(OperatorActions, GotoGivesThePlannerTheGoalAndReleasesAHeldRobot) {
  Mission m;
  OperatorRequests requests;
  ASSERT_TRUE(ApplyOperatorAction({ActionKind::kPause, "Alpha", {}}, m.targets, &requests).ok());
  ASSERT_TRUE(
      ApplyOperatorAction({ActionKind::kGoTo, "Alpha", {3.5, -1.25}}, m.targets, &requests).ok());
  ASSERT_TRUE(m.control.planner().operator_goal(0).has_value());
  EXPECT_NEAR(m.control.planner().operator_goal(0)->x, 3.5, 1e-12);
  EXPECT_NEAR(m.control.planner().operator_goal(0)->y, -1.25, 1e-12);
  EXPECT_FALSE(m.control.planner().held(0));
  EXPECT_FALSE(m.control.planner().operator_goal(1).has_value());
}

TEST(OperatorActions, DropTagReleasesATagNowAndTheDropPolicyCountsIt) {
  Mission m;
  m.statuses[0].mapping.distance_m = 7.5;
  OperatorRequests requests;
  ASSERT_TRUE(ApplyOperatorAction({ActionKind::kDropTag, "Alpha", {}}, m.targets, &requests).ok());
  ASSERT_EQ(m.robot(0).sent.size(), 1u);
  const auto* set = std::get_if<usarsim::Set>(&m.robot(0).sent[0]);
  ASSERT_NE(set, nullptr);
  EXPECT_EQ(usarsim::Encode(*set),
            usarsim::Encode(usarsim::Set{"RFIDReleaser", "Gun", "Release", std::nullopt}));
  EXPECT_EQ(m.drops[0].drops_requested, 1);
  EXPECT_NEAR(m.drops[0].distance_at_last_drop_m, 7.5, 1e-12);
}

TEST(OperatorActions, EndAndExportAreRequestsUnknownRobotsAndLostSessionsAreErrors) {
  Mission m;
  OperatorRequests requests;
  ASSERT_TRUE(ApplyOperatorAction({ActionKind::kExport, "", {}}, m.targets, &requests).ok());
  EXPECT_TRUE(requests.export_now);
  EXPECT_FALSE(requests.end_mission);
  ASSERT_TRUE(ApplyOperatorAction({ActionKind::kEndMission, "", {}}, m.targets, &requests).ok());
  EXPECT_TRUE(requests.end_mission);
  const Status unknown =
      ApplyOperatorAction({ActionKind::kPause, "Zulu", {}}, m.targets, &requests);
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().Message().find("Zulu"), std::string::npos);
  // A robot between sessions: the stop cannot be sent, the hold is kept all the same.
  m.robots[1]->StopSession();
  EXPECT_FALSE(ApplyOperatorAction({ActionKind::kPause, "Bravo", {}}, m.targets, &requests).ok());
  EXPECT_TRUE(m.control.planner().held(1));
}

TEST(OperatorActions, RecordsReadBackFromTheSessionLogWhichTheReplayReadsAsBefore) {
  const Action go{ActionKind::kGoTo, "Alpha", {1.5, -2.000001}};
  const std::string text = FormatActionRecord(12.5, go);
  EXPECT_EQ(text, "operator 12.500000 goto Alpha 1.5 -2.000001");
  for (const std::string& s : {text, "# " + text}) {
    auto back = ParseActionRecord(s);
    ASSERT_TRUE(back.ok()) << back.error().Message();
    EXPECT_NEAR(back->time_s, 12.5, 1e-9);
    EXPECT_EQ(back->action.kind, ActionKind::kGoTo);
    EXPECT_EQ(back->action.robot, "Alpha");
    EXPECT_NEAR(back->action.target_world.x, 1.5, 1e-9);
    EXPECT_NEAR(back->action.target_world.y, -2.000001, 1e-9);
  }
  EXPECT_FALSE(ParseActionRecord("start_utc 2026").ok());
  EXPECT_FALSE(ParseActionRecord("operator soon pause Alpha").ok());
  EXPECT_FALSE(ParseActionRecord("operator 1.0 dance Alpha").ok());

  const auto dir = manifold::testing::FreshTestDir("operator_actions");
  const std::string path = (dir / "session.log").string();
  {
    auto recorder = SessionRecorder::Create(path, {{"robots", "Alpha"}}, false);
    ASSERT_TRUE(recorder.ok());
    (*recorder)->Record("Alpha", io::Direction::kSent,
                        "INIT {ClassName USARBot.P2AT} {Name Alpha}");
    (*recorder)->RecordComment(FormatActionRecord(1.0, {ActionKind::kPause, "Alpha", {}}));
    (*recorder)->Record("Alpha", io::Direction::kSent, "DRIVE {Left 0.0000} {Right 0.0000}");
    (*recorder)->RecordComment(FormatActionRecord(2.0, go));
    (*recorder)->RecordComment(FormatActionRecord(3.0, {ActionKind::kEndMission, "", {}}));
    ASSERT_TRUE((*recorder)->Close().ok());
  }
  auto actions = ReadSessionActions(path);
  ASSERT_TRUE(actions.ok());
  ASSERT_EQ(actions->size(), 3u);
  EXPECT_EQ((*actions)[0].action.kind, ActionKind::kPause);
  EXPECT_NEAR((*actions)[1].time_s, 2.0, 1e-9);
  EXPECT_EQ((*actions)[2].action.kind, ActionKind::kEndMission);
  // The replay's reader sees the two protocol lines only.
  auto reader = io::SessionLogReader::Open(path);
  ASSERT_TRUE(reader.ok());
  int records = 0;
  while (reader->Next()) ++records;
  EXPECT_EQ(records, 2);
  EXPECT_TRUE(reader->warnings().empty());
  EXPECT_FALSE(ReadSessionActions((dir / "none.log").string()).ok());
}

}  // namespace
}  // namespace manifold::station

#include "station/startup.h"

#include <gtest/gtest.h>

#include "fake_robot.h"

namespace manifold::station {
namespace {

using testing::FakeRobot;

std::vector<std::string> lines;
auto Collect() {
  lines.clear();
  return [](const std::string& l) { lines.push_back(l); };
}

int CountGetStartPoses(const FakeRobot& r) {
  int n = 0;
  for (const auto& m : r.sent) n += std::holds_alternative<usarsim::GetStartPoses>(m) ? 1 : 0;
  return n;
}

TEST(WaitForStartPoses, AsksOnceAndReturnsThePosesWhenTheyCome) {
  FakeRobot first("R1");
  first.polls_before_start_poses = 5;
  first.start_poses = {{"S1", geometry::SE2(1.0, 2.0, 0.5)}};
  first.start_tags = {"S1"};
  ManualClock clock;
  auto poses = WaitForStartPoses(first, {"127.0.0.1:1", 10.0}, clock, nullptr, Collect());
  ASSERT_TRUE(poses.ok()) << poses.error().Message();
  EXPECT_EQ(poses->tags, std::vector<std::string>{"S1"});
  EXPECT_NEAR(poses->by_tag.at("S1").y(), 2.0, 1e-12);
  EXPECT_EQ(first.connects, 1);
  EXPECT_EQ(CountGetStartPoses(first), 1);
  EXPECT_NEAR(clock.NowS(), 5 * 0.02, 1e-9);  // five polls slept through, no more
}

TEST(WaitForStartPoses, GivesUpAfterTheTimeoutNamingTheServer) {
  FakeRobot first("R1");
  first.polls_before_start_poses = 1 << 30;
  ManualClock clock;
  auto poses = WaitForStartPoses(first, {"127.0.0.1:3000", 5.0}, clock, nullptr, Collect());
  ASSERT_FALSE(poses.ok());
  EXPECT_NE(poses.error().Message().find("within 5 s"), std::string::npos);
  EXPECT_NE(poses.error().Message().find("127.0.0.1:3000"), std::string::npos);
  EXPECT_GT(clock.NowS(), 5.0);
  EXPECT_LT(clock.NowS(), 5.1);
}

TEST(WaitForStartPoses, AnEndedSessionIsOpenedAgainAndAskedAgain) {
  FakeRobot first("R1");
  first.polls_before_start_poses = 10;
  first.end_session_at_poll = 3;  // the server went away before its NFO
  first.start_poses = {{"S1", {}}};
  ManualClock clock;
  auto poses = WaitForStartPoses(first, {"x:1", 0.0}, clock, nullptr, Collect());
  ASSERT_TRUE(poses.ok()) << poses.error().Message();
  EXPECT_EQ(first.connects, 2);
  EXPECT_EQ(first.joins, 1);
  EXPECT_EQ(CountGetStartPoses(first), 2);
}

TEST(WaitForStartPoses, SaysItIsWaitingOnlyWhenTheAttemptsGrowAndNotTooOften) {
  FakeRobot first("R1");
  first.polls_before_start_poses = 300;  // 6 s at 20 ms
  first.start_poses = {{"S1", {}}};
  ManualClock clock;
  auto poses = WaitForStartPoses(first, {"127.0.0.1:3000", 0.0}, clock, nullptr, Collect());
  ASSERT_TRUE(poses.ok());
  ASSERT_EQ(lines.size(), 1u);  // after 2 s, for attempt 1; no new attempt since
  EXPECT_NE(lines[0].find("waiting for the server at 127.0.0.1:3000 (attempt 1"),
            std::string::npos) << lines[0];

  FakeRobot flaky("R1");
  flaky.polls_before_start_poses = 300;
  flaky.start_poses = {{"S1", {}}};
  flaky.end_session_at_poll = 150;  // lost once at 3 s: attempt 2
  ManualClock c2;
  ASSERT_TRUE(WaitForStartPoses(flaky, {"h:1", 0.0}, c2, nullptr, Collect()).ok());
  ASSERT_EQ(lines.size(), 2u);  // attempt 1 at 2 s, attempt 2 at 4 s (2 s after the first note)
  EXPECT_NE(lines[1].find("(attempt 2"), std::string::npos) << lines[1];
}

TEST(WaitForStartPoses, StopsWhenAsked) {
  FakeRobot first("R1");
  first.polls_before_start_poses = 1 << 30;
  ManualClock clock;
  std::atomic<bool> stop{true};
  auto poses = WaitForStartPoses(first, {"x:1", 0.0}, clock, &stop, Collect());
  ASSERT_FALSE(poses.ok());
  EXPECT_NE(poses.error().Message().find("stopped before"), std::string::npos);
}

TEST(WaitForStartPoses, AConnectionThatCannotBeOpenedIsAnError) {
  FakeRobot first("R1");
  first.connect_ok = false;
  ManualClock clock;
  EXPECT_FALSE(WaitForStartPoses(first, {"x:1", 0.0}, clock, nullptr, Collect()).ok());
}

TEST(ResolveRobots, FillsFreeStartTagsInTheServersOrderAndRejectsUnknownOnes) {
  config::MissionConfig c = config::DefaultMissionConfig();
  c.robot_count = 3;
  auto r = ResolveRobots(c, {"S1", "S2", "S3", "S4"});
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->size(), 3u);
  EXPECT_EQ((*r)[0].name, "Robot1");
  EXPECT_EQ((*r)[2].start_tag.value_or(""), "S3");

  c.robots = {{"A", "USARBot.P2AT", std::string("S2"), std::nullopt},
              {"B", "USARBot.P2AT", std::nullopt, std::nullopt}};
  r = ResolveRobots(c, {"S1", "S2"});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ((*r)[1].start_tag.value_or(""), "S1");  // S2 is taken by A

  c.robots[0].start_tag = "Nowhere";
  r = ResolveRobots(c, {"S1", "S2"});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().Message().find("Nowhere"), std::string::npos);
  EXPECT_NE(r.error().Message().find("robots[0].start"), std::string::npos);

  c.robots.clear();
  c.robot_count = 3;
  EXPECT_FALSE(ResolveRobots(c, {"S1", "S2"}).ok());  // more robots than start poses
}

}  // namespace
}  // namespace manifold::station

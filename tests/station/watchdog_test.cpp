// The per-robot watchdog on a manual clock: stalled after stall_after_s of wall time, or of the
// server's time while other readings go on, without an accepted scan; resumed by a good scan; a
// new session is watched afresh. The mission's sim clock: jumps capped, backwards followed.
#include "station/watchdog.h"

#include <gtest/gtest.h>

#include "fake_robot.h"
#include "station/mission_clock.h"
#include "station/sim_clock.h"
#include "station/startup.h"

namespace manifold::station {
namespace {

using usarsim::client::ConnectionState;

LiveRobotStatus Connected(int session = 1) {
  LiveRobotStatus s;
  s.connection = ConnectionState::kConnected;
  s.sessions = session;
  return s;
}

TEST(RobotWatchdog, NoScanForTheWallTimeStallsAndAGoodScanResumes) {
  ManualClock clock(100.0);
  const WatchdogOptions o{2.0};
  RobotWatchdog dog;
  LiveRobotStatus s = Connected();
  EXPECT_EQ(dog.Step(o, s, clock.NowS()), WatchdogEvent::kNone);  // came up: watched from now
  s.scans_received = 5;
  clock.SleepS(1.5);
  EXPECT_EQ(dog.Step(o, s, clock.NowS()), WatchdogEvent::kNone);
  // Scans stop (say the server stalls, or every scan is refused): 2 s later it is stalled, once.
  s.validation.rejected = 9;
  s.validation.last_problem = "SEN RangeScanner: range 3 (nan m) is outside [-1, 21.05] m";
  clock.SleepS(1.9);
  EXPECT_EQ(dog.Step(o, s, clock.NowS()), WatchdogEvent::kNone);
  clock.SleepS(0.2);
  EXPECT_EQ(dog.Step(o, s, clock.NowS()), WatchdogEvent::kStalled);
  EXPECT_TRUE(dog.stalled());
  EXPECT_NE(dog.reason().find("no accepted scan for 2.1 s"), std::string::npos) << dog.reason();
  EXPECT_NE(dog.reason().find("9 readings refused"), std::string::npos) << dog.reason();
  clock.SleepS(5.0);
  EXPECT_EQ(dog.Step(o, s, clock.NowS()), WatchdogEvent::kNone);  // still stalled, said once
  s.scans_received = 6;
  EXPECT_EQ(dog.Step(o, s, clock.NowS()), WatchdogEvent::kResumed);
  EXPECT_FALSE(dog.stalled());
  EXPECT_EQ(dog.stalls(), 1u);
}

TEST(RobotWatchdog, SimTimePassingWithoutAScanStallsBeforeTheWallTime) {
  ManualClock clock;
  const WatchdogOptions o{3.0};
  RobotWatchdog dog;
  LiveRobotStatus s = Connected();
  s.scans_received = 1;
  s.sim_time_s = 10.0;
  s.reading_sim_s = 10.0;
  dog.Step(o, s, clock.NowS());
  // A server at time scale 10: the odometry runs 3.2 s of sim time in 0.32 s of wall time.
  clock.SleepS(0.32);
  s.reading_sim_s = 13.2;
  EXPECT_EQ(dog.Step(o, s, clock.NowS()), WatchdogEvent::kStalled);
  EXPECT_NE(dog.reason().find("of sim time"), std::string::npos) << dog.reason();
}

TEST(RobotWatchdog, AServerSilentAfterInitStallsTheRobotAndANewSessionStartsAfresh) {
  ManualClock clock;
  const WatchdogOptions o{2.0};
  RobotWatchdog dog;
  LiveRobotStatus s;  // connecting: not watched
  s.connection = ConnectionState::kConnecting;
  clock.SleepS(10.0);
  EXPECT_EQ(dog.Step(o, s, clock.NowS()), WatchdogEvent::kNone);
  s = Connected();
  EXPECT_EQ(dog.Step(o, s, clock.NowS()), WatchdogEvent::kNone);
  clock.SleepS(2.5);  // INIT sent, not a single reading back
  EXPECT_EQ(dog.Step(o, s, clock.NowS()), WatchdogEvent::kStalled);
  EXPECT_FALSE(dog.spawned());
  EXPECT_NE(dog.reason().find("did not spawn: no reading 2.5 s after the session began"),
            std::string::npos)
      << dog.reason();
  // Reconnected: a new session, watched from when it came up.
  s = Connected(2);
  EXPECT_EQ(dog.Step(o, s, clock.NowS()), WatchdogEvent::kNone);
  EXPECT_FALSE(dog.stalled());
  clock.SleepS(1.0);
  EXPECT_EQ(dog.Step(o, s, clock.NowS()), WatchdogEvent::kNone);
  // This time the robot exists (a reading came) and then its scans stop: a stall, not a spawn.
  s.reading_sim_s = 12.0;
  EXPECT_EQ(dog.Step(o, s, clock.NowS()), WatchdogEvent::kNone);
  EXPECT_TRUE(dog.spawned());
  clock.SleepS(2.5);
  EXPECT_EQ(dog.Step(o, s, clock.NowS()), WatchdogEvent::kStalled);
  EXPECT_NE(dog.reason().find("no accepted scan for 3.5 s"), std::string::npos) << dog.reason();
}

TEST(RobotWatchdog, RearmedAfterASilentSpawnItReportsTheNextSilenceAgain) {
  // The mission asks the server again to spawn a robot that stayed silent (its start was taken):
  // the watchdog, rearmed, reports a second silence after another stall_after_s, not at once.
  ManualClock clock;
  const WatchdogOptions o{2.0};
  RobotWatchdog dog;
  LiveRobotStatus s = Connected();
  EXPECT_EQ(dog.Step(o, s, clock.NowS()), WatchdogEvent::kNone);
  clock.SleepS(2.5);
  ASSERT_EQ(dog.Step(o, s, clock.NowS()), WatchdogEvent::kStalled);
  dog.Rearm(clock.NowS());
  EXPECT_FALSE(dog.stalled());
  clock.SleepS(1.5);
  EXPECT_EQ(dog.Step(o, s, clock.NowS()), WatchdogEvent::kNone);
  clock.SleepS(1.0);
  EXPECT_EQ(dog.Step(o, s, clock.NowS()), WatchdogEvent::kStalled);
  EXPECT_FALSE(dog.spawned());
  // The second INIT was accepted: readings come, the robot is spawned and watched as usual.
  dog.Rearm(clock.NowS());
  s.reading_sim_s = 3.0;
  EXPECT_EQ(dog.Step(o, s, clock.NowS()), WatchdogEvent::kNone);
  EXPECT_TRUE(dog.spawned());
}

TEST(DescribeStart, NamesTheTagTheLocationOrTheDefault) {
  RobotSpawn spawn;
  EXPECT_EQ(DescribeStart(spawn), "the server's default");
  spawn.world_T_start = geometry::SE2(1.5, -2.0, 0.3);
  EXPECT_EQ(DescribeStart(spawn), "location (1.50, -2.00, 0.30 rad)");
  spawn.start_tag = "PlayerStart2";
  EXPECT_EQ(DescribeStart(spawn), "start tag 'PlayerStart2'");
}

TEST(SimClock, CountsTheServersTimeWithoutItsJumpsAndFollowsAClockThatWentBack) {
  SimClock clock;
  EXPECT_FALSE(clock.Update({-1.0, -1.0}, 0.0).has_value());
  EXPECT_FALSE(clock.started());
  EXPECT_FALSE(clock.Update({100.0, -1.0}, 0.1).has_value());
  EXPECT_TRUE(clock.started());
  EXPECT_NEAR(clock.elapsed_s(), 0.0, 1e-12);  // counted from the first reading
  double wall = 0.1;
  for (int i = 1; i <= 10; ++i) {  // 1 s of a server at time scale 5, looked at every 20 ms
    wall += 0.02;
    EXPECT_FALSE(clock.Update({100.0 + 0.1 * i, 100.0 + 0.1 * i}, wall).has_value());
  }
  EXPECT_NEAR(clock.elapsed_s(), 1.0, 1e-9);
  // +1e7 s: reported and counted as at most max_time_scale x the wall time (100 x 0.02 s).
  wall += 0.02;
  const auto jump = clock.Update({1e7 + 101.0, 101.1}, wall, {"R1", "R2"});
  ASSERT_TRUE(jump.has_value());
  EXPECT_NE(jump->find("R1: the server's time jumped by"), std::string::npos) << *jump;
  EXPECT_NEAR(clock.elapsed_s(), 1.0 + 2.0, 1e-9);
  // A restarted server: R2's clock starts again; the mission's time goes on from there.
  const double before = clock.elapsed_s();
  wall += 0.02;
  const auto back = clock.Update({1e7 + 101.1, 0.2}, wall, {"R1", "R2"});
  ASSERT_TRUE(back.has_value());
  EXPECT_NE(back->find("R2: the server's time went back"), std::string::npos) << *back;
  EXPECT_NEAR(clock.elapsed_s(), before + 0.1, 1e-9);  // R1 went on by 0.1 s
  wall += 0.02;
  EXPECT_FALSE(clock.Update({1e7 + 101.2, 0.5}, wall).has_value());
  EXPECT_NEAR(clock.elapsed_s(), before + 0.4, 1e-9);  // the largest step: R2's 0.3 s
  EXPECT_EQ(clock.jumps(), 1u);
  EXPECT_EQ(clock.backwards(), 1u);
}

TEST(SimClock, TwoRobotsReadInTurnCountTheServersTimeOnce) {
  // Two robots at 5 Hz on one server clock whose readings reach the mission in different looks
  // (the live case: each robot's session thread delivers on its own). 10 s of the server's time
  // are 10 s of the mission's, not the sum of both robots' steps.
  SimClock clock;
  double wall = 0.0, r1 = 50.0, r2 = 50.1;
  clock.Update({r1, r2}, wall);
  for (int i = 0; i < 50; ++i) {
    wall += 0.1;
    r1 += 0.2;
    clock.Update({r1, r2}, wall);  // R1's new scan
    wall += 0.1;
    r2 += 0.2;
    clock.Update({r1, r2}, wall);  // then R2's
  }
  EXPECT_NEAR(clock.elapsed_s(), r2 - 50.0, 1e-9);
  // A robot that joins later, on the same clock, neither advances nor holds the mission's time.
  wall += 0.1;
  clock.Update({r1 + 0.2, r2, 60.2}, wall);
  EXPECT_NEAR(clock.elapsed_s(), 10.2, 1e-9);
  EXPECT_EQ(clock.jumps(), 0u);
  EXPECT_EQ(clock.backwards(), 0u);
}

}  // namespace
}  // namespace manifold::station

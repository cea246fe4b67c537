// Live missions end to end over loopback TCP: the simulator server in this process on the
// testroom world, the station's mission against it. Coverage, precision and trajectory error
// are scored against the simulator's truth (station/scoring.h); the session life cycle (server
// late, connection lost, stop request) and live/replay agreement are checked too.
#include "station/mission.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "evaluation/cleared_truth.h"
#include "evaluation/landmark_score.h"
#include "evaluation/scoring.h"
#include "io/session_log.h"
#include "io/tum.h"
#include "sim_fixture.h"
#include "station/replay.h"
#include "support/files.h"

// ThreadSanitizer: GDAL (under OpenCV's imread, used by config::LoadWorld) takes its locks in an
// order TSan reports as a potential deadlock; not manifold's code (as in usarsim_client tests).
extern "C" const char* __tsan_default_suppressions() { return "deadlock:libgdal.so\n"; }

namespace manifold::station {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

using testing::FreePort;
using testing::Simulator;
using testing::Testroom;

MissionOptions Options(std::uint16_t port, const fs::path& out, int robots, double duration_s) {
  return testing::TestMission(port, out, robots, duration_s);
}

using Lines = manifold::testing::StatusLines;

TEST(Mission, TwoRobotsMapTheTestroomAccuratelyAndReplayReproducesIt) {
  const fs::path dir = testing::FreshTestDir("mission");
  Simulator sim(10.0, (dir / "truth").string());
  MissionOptions o = Options(sim.port(), dir / "out", 2, 45.0);
  // Bit for bit needs the SLAM threads alone on the graph: a live online closing pass applies
  // when its search ends, at no scan a replay can know (OnlineClosingLiveAndItsReplayAgree).
  o.config.slam.online_every_nodes = 0;
  Lines lines;
  o.status = lines.Sink();
  auto result = RunMission(o);
  sim.Stop();
  ASSERT_TRUE(result.ok()) << result.error().Message();
  EXPECT_EQ(result->stop_reason, "duration");
  ASSERT_EQ(result->robots.size(), 2u);
  for (const auto& r : result->robots) {
    // 45 sim s of 5 Hz scans; none may be lost between the connection and the SLAM thread.
    EXPECT_GT(r.scans_processed, 200u) << r.name;
    EXPECT_EQ(r.scans_dropped, 0u) << r.name;
    EXPECT_GT(r.distance_m, 3.0) << r.name << " hardly moved";
    EXPECT_EQ(r.tracks, 1u);
  }
  for (const char* f :
       {"map.png", "map.pgm", "map.yaml", "graph.g2o", "landmarks.csv", "summary.yaml",
        "session.log", "trajectories/Robot1.tum", "trajectories/Robot2.tum", "report/map.tif",
        "report/jury.tif", "report/annotated.png", "report/victims.txt", "report/tags.csv",
        "report/report.yaml"}) {
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  }
  EXPECT_NE(lines.text.find("Robot1: connected"), std::string::npos) << lines.text;
  // The simulator speaks UDK by default; the station tells it from the lines.
  EXPECT_NE(testing::ReadText(dir / "out" / "summary.yaml").find("dialect: udk}"),
            std::string::npos);

  // Against the simulator's truth: the office targets, on the small world.
  auto score =
      evaluation::ScoreMission((dir / "out").string(), Testroom(), (dir / "truth").string());
  ASSERT_TRUE(score.ok()) << score.error().Message();
  std::printf("testroom, 2 robots, 45 s: coverage %.3f, precision %.3f, RMSE %.3f / %.3f m\n",
              score->map.coverage, score->map.precision,
              score->robots.size() > 0 ? score->robots[0].agreement.ate_rmse_m : -1.0,
              score->robots.size() > 1 ? score->robots[1].agreement.ate_rmse_m : -1.0);
  EXPECT_GE(score->map.coverage, 0.60);
  EXPECT_GE(score->map.precision, 0.95);
  ASSERT_EQ(score->robots.size(), 2u);
  for (const auto& r : score->robots) {
    ASSERT_TRUE(r.has_truth) << r.name;
    EXPECT_GT(r.agreement.matched, 200u);
    EXPECT_LE(r.agreement.ate_rmse_m, 0.10) << r.name;
  }
  // The testroom has RFID tags and victims everywhere: both robots saw some.
  EXPECT_NE(testing::ReadText(dir / "out" / "landmarks.csv").find("rfid,"), std::string::npos);

  // Live/replay agreement: the session log replays to the same trajectories and map, bit for
  // bit (no scan was dropped live, checked above).
  ReplayOptions ro;
  ro.config = o.config.slam;
  ro.write_report = true;
  auto replayed = Replay((dir / "out" / "session.log").string(), (dir / "replay").string(), ro);
  ASSERT_TRUE(replayed.ok()) << replayed.error().Message();
  // The simulator described its victim sensor: no default was needed.
  EXPECT_TRUE(replayed->report_notes.empty()) << replayed->report_notes.front();
  for (const char* f : {"trajectories/Robot1.tum", "trajectories/Robot2.tum", "map.pgm",
                        "landmarks.csv", "graph.g2o", "report/victims.txt", "report/victims.csv",
                        "report/tags.csv", "report/paths.geojson", "report/jury.tif"}) {
    EXPECT_EQ(testing::ReadText(dir / "out" / f), testing::ReadText(dir / "replay" / f)) << f;
  }
}

// Online loop closing (station/online_closer.h) while the robots map: passes run on a thread of
// their own, the SLAM threads are parked only to apply them, the result holds the testroom's
// targets, and the session log's replay (closing with the same period) agrees with the live
// trajectories to a few centimetres (not bit for bit: live, a pass applies when its search ends).
TEST(Mission, OnlineClosingLiveAndItsReplayAgree) {
  const fs::path dir = testing::FreshTestDir("mission");
  Simulator sim(10.0, (dir / "truth").string());
  MissionOptions o = Options(sim.port(), dir / "out", 2, 45.0);
  o.config.slam.online_every_nodes = 10;  // some 40-60 nodes in 45 s: several passes
  auto result = RunMission(o);
  sim.Stop();
  ASSERT_TRUE(result.ok()) << result.error().Message();
  EXPECT_GE(result->online_closings, 2u);
  const std::string summary = testing::ReadText(dir / "out" / "summary.yaml");
  EXPECT_NE(summary.find("online_closings: " + std::to_string(result->online_closings)),
            std::string::npos);
  auto score =
      evaluation::ScoreMission((dir / "out").string(), Testroom(), (dir / "truth").string());
  ASSERT_TRUE(score.ok()) << score.error().Message();
  EXPECT_GE(score->map.precision, 0.95);
  ASSERT_EQ(score->robots.size(), 2u);
  for (const auto& r : score->robots) EXPECT_LE(r.agreement.ate_rmse_m, 0.10) << r.name;

  ReplayOptions ro;
  ro.config = o.config.slam;
  auto replayed = Replay((dir / "out" / "session.log").string(), (dir / "replay").string(), ro);
  ASSERT_TRUE(replayed.ok()) << replayed.error().Message();
  EXPECT_GE(replayed->online_closings, 2u);
  for (const char* f : {"trajectories/Robot1.tum", "trajectories/Robot2.tum"}) {
    auto live = io::ReadTum((dir / "out" / f).string());
    auto again = io::ReadTum((dir / "replay" / f).string());
    ASSERT_TRUE(live.ok() && again.ok()) << f;
    ASSERT_EQ(live->size(), again->size()) << f;
    double worst = 0.0;
    for (std::size_t i = 0; i < live->size(); ++i) {
      worst = std::max(worst,
                       ((*live)[i].pose.translation() - (*again)[i].pose.translation()).Norm());
    }
    std::printf("%s: live and replay at most %.4f m apart (%zu online closings live, %zu in "
                "the replay)\n", f, worst, result->online_closings, replayed->online_closings);
    EXPECT_LT(worst, 0.05) << f;
  }
}

// UT2004's VictSensor reports body parts and no victim: the report clusters them into victims.
// Every victim truly in the sensor's view (the simulator's test on its true poses) is reported
// within 0.5 m (the target), and nothing else; the replay of the session log gives the
// same victims.
TEST(Mission, Ut2004VictSensorPartsBecomeReportedVictimsAndReplayGivesTheSame) {
  const fs::path dir = testing::FreshTestDir("mission");
  const std::string world = std::string(MANIFOLD_SOURCE_DIR) + "/maps/office-ut2004/world.yaml";
  Simulator sim(6.0, (dir / "truth").string(), 0, world);
  MissionOptions o = Options(sim.port(), dir / "out", 2, 20.0);
  // Robot1 starts in Victim9's room, 2.6 m west of it and facing it (explored from the start
  // poses alone, whether a victim comes into view within a short run depends on the planner's
  // timing: 1 in one 60 s run, 0 in the next); Robot2 at the first start pose. 20 s: in a 30 s
  // run Robot1 also glimpsed Victim4 in its last 0.3 s (4 reports of a few parts), reported
  // 0.479 m off (the centroid of the parts in view leans towards them): within the target, but
  // by the end's timing, which this test is not about.
  o.config.robots = {{"Robot1", "USARBot.P2AT", std::nullopt, geometry::SE2(4.0, 5.9, 0.0)},
                     {"Robot2", "USARBot.P2AT", "Start1", std::nullopt}};
  auto result = RunMission(o);
  sim.Stop();
  ASSERT_TRUE(result.ok()) << result.error().Message();
  EXPECT_EQ(result->stop_reason, "duration");
  auto truth = evaluation::LoadClearedTruth(world, (dir / "truth").string());
  ASSERT_TRUE(truth.ok()) << truth.error().Message();
  auto score = evaluation::ScoreLandmarkFiles((dir / "out" / "report").string(),
                                              (dir / "truth" / "landmarks.csv").string());
  ASSERT_TRUE(score.ok()) << score.error().Message();
  const auto& v = score->victims;
  std::printf(
      "office-ut2004, 2 robots, 20 s: %zu victims in view, %zu reported, %zu false, "
      "RMS %.3f m, max %.3f m\n",
      truth->victims_in_view.size(), v.estimates, v.false_reports, v.rms_m, v.max_m);
  // Measured: Victim9 (6.57, 5.90) in view, reported 0.067-0.148 m off over five runs.
  ASSERT_FALSE(truth->victims_in_view.empty()) << "no victim in view: the test proves nothing";
  for (const std::int64_t id : truth->victims_in_view) {
    const auto pair =
        std::find_if(v.pairs.begin(), v.pairs.end(),
                     [&](const evaluation::LandmarkPair& p) { return p.truth.id == id; });
    ASSERT_NE(pair, v.pairs.end()) << "victim " << id << " was in view and is not reported";
    EXPECT_LE(pair->error_m, 0.5) << "victim " << id;
  }
  EXPECT_EQ(v.false_reports, 0u);
  const std::string txt = testing::ReadText(dir / "out" / "report" / "victims.txt");
  EXPECT_NE(txt.find(", 0, VictSensor\n"), std::string::npos) << txt;

  ReplayOptions ro;
  ro.config = o.config.slam;
  ro.write_report = true;
  auto replayed = Replay((dir / "out" / "session.log").string(), (dir / "replay").string(), ro);
  ASSERT_TRUE(replayed.ok()) << replayed.error().Message();
  // landmarks.csv lists them too (map.png draws them), live and replayed alike.
  EXPECT_NE(testing::ReadText(dir / "out" / "landmarks.csv").find("victim,"), std::string::npos);
  for (const char* f : {"report/victims.txt", "report/victims.csv", "landmarks.csv"}) {
    EXPECT_EQ(testing::ReadText(dir / "out" / f), testing::ReadText(dir / "replay" / f)) << f;
  }
}

// A server that drops the GETCONF / GETGEO sent right after INIT (the robot exists 0.3 s later,
// as on a real server) is asked again while its readings are held: the replies come, and every
// scan (the held ones too) has the laser's mount (0.144 m ahead on the P2AT) instead of none.
TEST(Mission, ALaserWhoseConfAndGeoWereDroppedIsAskedAgain) {
  const fs::path dir = testing::FreshTestDir("mission");
  Simulator sim(5.0, "", 0, testing::Testroom(),
                [](sim::SimOptions& s) { s.server.spawn_delay_s = 0.3; });
  MissionOptions o = Options(sim.port(), dir / "out", 1, 8.0);
  auto result = RunMission(o);
  sim.Stop();
  ASSERT_TRUE(result.ok()) << result.error().Message();
  ASSERT_EQ(result->robots.size(), 1u);
  std::ifstream in(dir / "out" / "session.log");
  ASSERT_TRUE(in.good());
  StreamDecoder decoder;
  std::vector<StreamInput> out;
  int asks = 0, conf_replies = 0;
  for (std::string text; std::getline(in, text);) {
    auto record = io::ParseSessionRecord(text);
    if (!record) continue;
    if (record->direction == io::Direction::kSent &&
        record->line.rfind("GETCONF {Type RangeScanner}", 0) == 0) {
      ++asks;
    }
    if (record->direction == io::Direction::kReceived &&
        record->line.rfind("CONF {Type RangeScanner}", 0) == 0) {
      ++conf_replies;
    }
    static_cast<void>(decoder.Feed(record->robot, record->line, &out));
  }
  decoder.Flush(&out);
  EXPECT_GE(asks, 2);  // the lost one, then at least one more
  EXPECT_LE(asks, 4);  // at most 3 more
  EXPECT_GE(conf_replies, 1);
  int scans = 0, without_mount = 0;  // UDK writes the 0.144 m mount as 0.14
  for (const auto& e : out) {
    if (const auto* s = std::get_if<ScanInput>(&e)) {
      ++scans;
      without_mount += std::abs(s->scan->robot_T_laser.x() - 0.144) > 0.01;
    }
  }
  EXPECT_GT(scans, 20);
  EXPECT_EQ(without_mount, 0) << "of " << scans << " scans";
}

TEST(Mission, WaitsForAServerThatStartsLateAndSaysSo) {
  const fs::path dir = testing::FreshTestDir("mission");
  const std::uint16_t port = FreePort();
  MissionOptions o = Options(port, dir / "out", 1, 5.0);
  Lines lines;
  o.status = lines.Sink();
  Result<MissionSummary> result = Error{"not run", "test"};
  std::thread mission([&] { result = RunMission(o); });
  std::this_thread::sleep_for(2500ms);  // the client retries with backoff meanwhile
  {
    Simulator sim(10.0, "", port);
    mission.join();
  }
  ASSERT_TRUE(result.ok()) << result.error().Message();
  EXPECT_EQ(result->stop_reason, "duration");
  EXPECT_GT(result->robots.at(0).scans_processed, 15u);
  EXPECT_NE(lines.text.find("waiting for the server"), std::string::npos) << lines.text;
}

TEST(Mission, NoServerWithinTheStartupTimeoutIsAClearError) {
  const fs::path dir = testing::FreshTestDir("mission");
  MissionOptions o = Options(FreePort(), dir / "out", 1, 5.0);
  o.startup_timeout_s = 1.0;
  auto result = RunMission(o);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().Message().find("no start poses"), std::string::npos)
      << result.error().Message();
}

TEST(Mission, ALostRobotReconnectsAsANewComponentWhileTheOtherGoesOn) {
  const fs::path dir = testing::FreshTestDir("mission");
  Simulator sim(8.0, "");
  MissionOptions o = Options(sim.port(), dir / "out", 2, 20.0);
  o.reconnect_delay_s = 0.3;
  // Online closing would merge the new track into the team's component (one world frame).
  o.config.slam.online_every_nodes = 0;
  Lines lines;
  o.status = lines.Sink();
  Result<MissionSummary> result = Error{"not run", "test"};
  std::thread mission([&] { result = RunMission(o); });
  std::this_thread::sleep_for(1500ms);  // ~12 sim s
  EXPECT_EQ(sim.server().DisconnectRobot("Robot2"), 1u);
  mission.join();
  sim.Stop();
  ASSERT_TRUE(result.ok()) << result.error().Message();
  EXPECT_EQ(result->stop_reason, "duration");
  const RobotSummary& r1 = result->robots.at(0);
  const RobotSummary& r2 = result->robots.at(1);
  EXPECT_EQ(r1.sessions, 1u);
  EXPECT_EQ(r1.tracks, 1u);
  // 30 sim s at 5 Hz is 150 scans: the other robot went on. Had it stopped with Robot2's loss,
  // a few sim seconds in, it would have fewer than 60; under ThreadSanitizer it gets ~110 (its
  // first seconds are slow), in Release ~150.
  EXPECT_GT(r1.scans_processed, 80u);
  EXPECT_EQ(r2.sessions, 2u);
  EXPECT_EQ(r2.tracks, 2u);  // its new track started a new component
  EXPECT_GE(result->components, 3u);
  EXPECT_NE(lines.text.find("Robot2: lost"), std::string::npos) << lines.text;
  EXPECT_NE(lines.text.find("Robot2: reconnecting"), std::string::npos) << lines.text;
}

TEST(Mission, ARobotWhoseStartIsTakenIsSpawnedOnceItIsFree) {
  // Both robots start on Start1: the simulator refuses Robot2's INIT without a word (it would
  // overlap Robot1), as it does for a robot respawning where its teammate drives by. The station
  // asks again after each stall_after_s of silence; Robot1 has driven off by then.
  const fs::path dir = testing::FreshTestDir("mission");
  Simulator sim(4.0, "");
  // 60 s: time after the last ask (24 sim s) for Robot2's scans, should Robot1 be slow to leave
  // the spot on a loaded machine (the test failed once beside the full suite with 30 s).
  MissionOptions o = Options(sim.port(), dir / "out", 2, 60.0);
  o.config.robots = {{"Robot1", "USARBot.P2AT", "Start1", std::nullopt},
                     {"Robot2", "USARBot.P2AT", "Start1", std::nullopt}};
  o.config.stall_after_s = 2.0;  // wall: asks at 2, 4 and 6 s (8, 16, 24 sim s in Release)
  Lines lines;
  o.status = lines.Sink();
  auto result = RunMission(o);
  sim.Stop();
  ASSERT_TRUE(result.ok()) << result.error().Message();
  const std::string text = lines.Get();
  EXPECT_NE(text.find("Robot2: did not spawn"), std::string::npos) << text;
  EXPECT_NE(text.find("asking again (1 of 3)"), std::string::npos) << text;
  const RobotSummary& r2 = result->robots.at(1);
  EXPECT_EQ(r2.sessions, 1u);  // the same connection: asked again, not reconnected
  EXPECT_GT(r2.scans_processed, 20u) << text;
  EXPECT_GT(result->robots.at(0).scans_processed, 60u);
}

TEST(Mission, AStopRequestEndsTheMissionAndWritesTheOutputs) {
  const fs::path dir = testing::FreshTestDir("mission");
  Simulator sim(4.0, "");
  std::atomic<bool> stop{false};
  MissionOptions o = Options(sim.port(), dir / "out", 2, 1000.0);
  o.stop = &stop;
  Result<MissionSummary> result = Error{"not run", "test"};
  std::thread mission([&] { result = RunMission(o); });
  std::this_thread::sleep_for(2000ms);
  stop = true;
  mission.join();
  ASSERT_TRUE(result.ok()) << result.error().Message();
  EXPECT_EQ(result->stop_reason, "stop requested");
  EXPECT_LT(result->sim_duration_s, 100.0);
  EXPECT_TRUE(fs::exists(dir / "out" / "map.png"));
  EXPECT_NE(testing::ReadText(dir / "out" / "summary.yaml").find("stop_reason: \"stop requested\""),
            std::string::npos);
}

TEST(Mission, AnExistingSessionLogIsNeverOverwrittenWithoutOverwrite) {
  const fs::path dir = testing::FreshTestDir("mission");
  fs::create_directories(dir / "out");
  { std::ofstream(dir / "out" / "session.log") << "precious\n"; }
  MissionOptions o = Options(FreePort(), dir / "out", 1, 5.0);
  auto result = RunMission(o);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(testing::ReadText(dir / "out" / "session.log"), "precious\n");
}

}  // namespace
}  // namespace manifold::station

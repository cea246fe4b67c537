#include "station/replay.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <thread>

#include "io/atomic_file.h"
#include "io/session_log.h"
#include "io/tum.h"
#include "mission_viewer.h"
#include "station/replay_view.h"
#include "station/scan_source.h"
#include "support/files.h"
#include "support/synthetic_world.h"
#include "usarsim/frames.h"
#include "usarsim/laser.h"
#include "usarsim/messages.h"

namespace manifold::station {
namespace {

using geometry::SE2;
namespace synth = manifold::testing;
namespace fs = std::filesystem;


synth::World Building() {
  synth::World w;
  w.AddBox(-3, -3, 13, 5);
  w.AddBox(2, -1, 3, 0);
  w.AddBox(7, 2, 8.5, 3);
  w.AddBox(10, -2, 10.5, -1.2);
  return w;
}

// Poses along a straight drive with a gentle weave, one every 0.08 m.
std::vector<SE2> Drive(const SE2& start, int n) {
  std::vector<SE2> out;
  for (int i = 0; i < n; ++i) {
    out.push_back(start * SE2(0.08 * i, 0.3 * std::sin(0.05 * i), 0.1 * std::cos(0.05 * i) - 0.1));
  }
  return out;
}

std::string FlaserLine(const scan::LaserScan& s, const SE2& odom, double t) {
  std::string line = "FLASER " + std::to_string(s.ranges_m.size());
  char buf[64];
  for (float r : s.ranges_m) {
    std::snprintf(buf, sizeof buf, " %.3f", r >= s.range_max_m ? 81.91 : r);
    line += buf;
  }
  std::snprintf(buf, sizeof buf, " %.4f %.4f %.4f", odom.x(), odom.y(), odom.theta());
  line += std::string(buf) + buf;
  std::snprintf(buf, sizeof buf, " %.6f host %.6f\n", t, t);
  return line + buf;
}

// A CARMEN log of the drive; line 6 is corrupt.
std::string CarmenLog(const std::vector<SE2>& path) {
  std::string text = "# synthetic log\nPARAM robot_name test 0 host 0\n";
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i == 3) text += "FLASER 361 1.0 2.0 truncated\n";
    auto s = synth::Cast(Building(), path[i], synth::LaserSpec{}, 7 + i);
    text += FlaserLine(s, path[i], 1000.0 + 0.2 * static_cast<double>(i));
  }
  return text;
}


TEST(Replay, CarmenLogGivesOutputsWithOnePosePerScanAndReportsCorruptLines) {
  const auto dir = testing::FreshTestDir("replay");
  const auto path = Drive(SE2(), 120);
  ASSERT_TRUE(io::WriteFileAtomically((dir / "log.clf").string(), CarmenLog(path)));
  auto r = Replay((dir / "log.clf").string(), (dir / "out").string(), {});
  ASSERT_TRUE(r.ok()) << r.error().Message();
  EXPECT_EQ(r->scans, path.size());
  EXPECT_EQ(r->lines_skipped, 1u);
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_NE(r->warnings[0].find("line 6"), std::string::npos) << r->warnings[0];
  for (const char* f : {"trajectory.tum", "graph.g2o", "map.pgm", "map.yaml", "map.png", "summary.yaml"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  auto traj = io::ReadTum((dir / "out" / "trajectory.tum").string());
  ASSERT_TRUE(traj.ok());
  ASSERT_EQ(traj->size(), path.size());
  for (std::size_t i = 0; i < path.size(); ++i) {
    EXPECT_NEAR((*traj)[i].timestamp_s, 1000.0 + 0.2 * i, 1e-6);
    // Laser only, 9.5 m of driving: within 5 cm of the truth.
    EXPECT_LT(((*traj)[i].pose.translation() - path[i].translation()).Norm(), 0.05) << i;
  }
  EXPECT_NE(testing::ReadText(dir / "out" / "summary.yaml").find("lines_skipped: 1"), std::string::npos);
}

// A GMapping-corrected log: after each scan an ODOM line repeating the scan's corrected pose
// resets the raw odometry to it (its ipc_timestamp is usually 0, but not always); the raw lines
// after it go on from there. The scans' odometry must chain the raw increments and skip the
// resets (a jump of frame, not motion).
TEST(Replay, OdometryResetsOfCorrectedLogsAreNotMotion) {
  const fs::path dir = testing::FreshTestDir("replay");
  auto s = synth::Cast(Building(), SE2(), synth::LaserSpec{}, 3);
  std::string text = "ODOM 0 0 0 0 0 0 0.100000 host 0.1\n";
  text += FlaserLine(s, SE2(5.0, 5.0, 1.0), 0.2);             // at its corrected pose
  text += "ODOM 5.0 5.0 1.0 0 0 0 0.250000 host 0.25\n";       // reset to it (stamped)
  text += "ODOM 5.0 5.0 1.1 0 0 0 0.300000 host 0.3\n";        // raw: turned 0.1 rad
  text += "ODOM 5.540302 5.841471 1.1 0 0 0 0.400000 host 0.4\n";  // raw: 1 m ahead at 1 rad
  text += FlaserLine(s, SE2(5.5, 5.8, 1.1), 0.4);
  ASSERT_TRUE(io::WriteFileAtomically((dir / "c.log").string(), text).ok());
  auto source = OpenScanSource((dir / "c.log").string());
  ASSERT_TRUE(source.ok()) << source.error().Message();
  auto first = (*source)->Next();
  auto second = (*source)->Next();
  ASSERT_TRUE(first && second);
  const auto& a = std::get<ScanInput>(*first);
  const auto& b = std::get<ScanInput>(*second);
  ASSERT_TRUE(a.odom_T_robot && b.odom_T_robot);
  // Raw motion after the reset: a 0.1 rad turn (1.0 -> 1.1), then 1 m along raw heading 1.0,
  // which is straight ahead of the first scan's heading: (1, 0, 0.1) from scan one. Taking the
  // reset as motion would have moved the robot by (5, 5, 1) instead.
  const SE2 d = Between(*a.odom_T_robot, *b.odom_T_robot);
  EXPECT_NEAR(d.x(), 1.0, 1e-5);
  EXPECT_NEAR(d.y(), 0.0, 1e-5);
  EXPECT_NEAR(d.theta(), 0.1, 1e-6);
  EXPECT_FALSE((*source)->SharesWorldFrame());
}

TEST(Replay, SameInputGivesBitIdenticalOutputs) {
  const auto dir = testing::FreshTestDir("replay");
  ASSERT_TRUE(io::WriteFileAtomically((dir / "log.clf").string(), CarmenLog(Drive(SE2(), 80))));
  ASSERT_TRUE(Replay((dir / "log.clf").string(), (dir / "a").string(), {}).ok());
  ASSERT_TRUE(Replay((dir / "log.clf").string(), (dir / "b").string(), {}).ok());
  for (const char* f : {"trajectory.tum", "graph.g2o", "map.pgm", "map.yaml", "map.png"})
    EXPECT_EQ(testing::ReadText(dir / "a" / f), testing::ReadText(dir / "b" / f)) << f;
}

// Online loop closing (loop_closure.online_every_nodes): closures are found and refitted while
// the log is replayed, the SLAM goes on from the refitted poses, the outputs stay accurate and
// deterministic.
TEST(Replay, OnlineLoopClosingClosesTheLapWhileReplaying) {
  const auto dir = testing::FreshTestDir("replay");
  // Two laps around the building's middle.
  const auto path = synth::PolygonLaps({{-2, -2.5}, {12, -2.5}, {12, 4}, {-2, 4}}, 2);
  ASSERT_TRUE(io::WriteFileAtomically((dir / "log.clf").string(), CarmenLog(path)));
  ReplayOptions o;
  o.config.online_every_nodes = 10;
  // Without re-localisation the second lap makes nodes of its own (with it, the robot goes on
  // from the first lap's nodes and there is no loop left to close).
  o.config.slam.relocalize = false;
  auto r = Replay((dir / "log.clf").string(), (dir / "a").string(), o);
  ASSERT_TRUE(r.ok()) << r.error().Message();
  EXPECT_GT(r->online_closings, 5u);
  EXPECT_GT(r->online_closure_links, 0u);  // the second lap meets the first
  EXPECT_EQ(r->components, 1u);
  auto traj = io::ReadTum((dir / "a" / "trajectory.tum").string());
  ASSERT_TRUE(traj.ok());
  ASSERT_EQ(traj->size(), path.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    worst = std::max(worst, ((*traj)[i].pose.translation() - path[i].translation()).Norm());
  }
  EXPECT_LT(worst, 0.05);  // 2 x 41 m of laser-only driving
  EXPECT_NE(testing::ReadText(dir / "a" / "summary.yaml").find("online_closure_links: " +
                                                  std::to_string(r->online_closure_links)),
            std::string::npos);
  ASSERT_TRUE(Replay((dir / "log.clf").string(), (dir / "b").string(), o).ok());
  for (const char* f : {"trajectory.tum", "graph.g2o", "map.pgm"})
    EXPECT_EQ(testing::ReadText(dir / "a" / f), testing::ReadText(dir / "b" / f)) << f;
}

TEST(Replay, UnreadableInputIsAnErrorAndWritesNothing) {
  const auto dir = testing::FreshTestDir("replay");
  auto r = Replay((dir / "missing.clf").string(), (dir / "out").string(), {});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().Message().find("missing.clf"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "out"));
  ASSERT_TRUE(io::WriteFileAtomically((dir / "text.log").string(), "hello\nworld\n"));
  auto t = Replay((dir / "text.log").string(), (dir / "out").string(), {});
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error().Message().find("no laser scans"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// A two-robot session log as the station records it: start poses, INIT by tag, then lasers.
TEST(Replay, SessionLogReplaysEveryRobotFromItsStartPose) {
  const auto dir = testing::FreshTestDir("replay");
  const std::string log = (dir / "session.log").string();
  auto writer = io::SessionLogWriter::Create(log, {{"world", "synthetic"}});
  ASSERT_TRUE(writer.ok()) << writer.error().Message();
  const SE2 start_a(0.0, 0.0, 0.0), start_b(1.0, 2.5, -0.2);
  usarsim::NfoStartPoses poses;
  for (auto [tag, p] : {std::pair{"StartA", start_a}, std::pair{"StartB", start_b}}) {
    const usarsim::Pose3 wire = usarsim::WorldSE2ToWire(p);
    poses.poses.push_back({tag, wire.location, wire.orientation});
  }
  const auto path_a = Drive(start_a, 60), path_b = Drive(start_b, 60);
  for (const char* name : {"A", "B"}) {
    ASSERT_TRUE(writer->Append(0.0, name, io::Direction::kSent, "GETSTARTPOSES"));
    ASSERT_TRUE(writer->Append(0.01, name, io::Direction::kReceived, usarsim::Encode(poses)));
    usarsim::Init init;
    init.name = name;
    init.start = std::string("Start") + name;
    ASSERT_TRUE(writer->Append(0.02, name, io::Direction::kSent, usarsim::Encode(init)));
  }
  for (int i = 0; i < 60; ++i) {
    for (auto [name, path] : {std::pair{"A", &path_a}, std::pair{"B", &path_b}}) {
      auto s = synth::Cast(Building(), (*path)[i], synth::LaserSpec{181, 3.1415, 20.0, 0.01}, 50 + i);
      auto reading = usarsim::FromLaserScan(s, "Scanner1");
      reading.time_s = 0.2 * i;
      ASSERT_TRUE(writer->Append(0.2 * i, name, io::Direction::kReceived, usarsim::Encode(reading)));
    }
  }
  ASSERT_TRUE(writer->Append(12.0, "A", io::Direction::kReceived, "SEN {Type RangeScanner} {Range 1,x}"));
  ASSERT_TRUE(writer->Close());
  // A previous run's outputs in the folder, of other robots, and files manifold did not write.
  const fs::path out = dir / "out";
  for (const char* f : {"trajectories/Old.tum", "trajectory.tum", "report/victims.txt", "map.png"}) {
    fs::create_directories((out / f).parent_path());
    testing::WriteText(out / f, "previous run\n");
  }
  testing::WriteText(out / "notes.txt", "the operator's\n");
  testing::WriteText(out / "trajectories" / "notes.txt", "the operator's\n");
  // A replay that fails leaves them as they were.
  testing::WriteText(dir / "text.log", "hello\n");
  ASSERT_FALSE(Replay((dir / "text.log").string(), out.string(), {}).ok());
  EXPECT_TRUE(fs::exists(out / "trajectories" / "Old.tum"));
  auto r = Replay(log, out.string(), {});
  ASSERT_TRUE(r.ok()) << r.error().Message();
  // One that succeeds replaces all of them: no trajectory of the previous run stays beside the
  // new ones, and nothing else is touched.
  EXPECT_FALSE(fs::exists(out / "trajectories" / "Old.tum"));
  EXPECT_FALSE(fs::exists(out / "trajectory.tum"));
  EXPECT_FALSE(fs::exists(out / "report"));
  EXPECT_EQ(r->previous_outputs_removed, 4u);  // map.png written again, counted as removed
  EXPECT_EQ(testing::ReadText(out / "notes.txt"), "the operator's\n");
  EXPECT_EQ(testing::ReadText(out / "trajectories" / "notes.txt"), "the operator's\n");
  EXPECT_EQ(r->robots, 2u);
  EXPECT_EQ(r->scans, 120u);
  EXPECT_EQ(r->lines_skipped, 1u);
  for (auto [name, path] : {std::pair{"A", &path_a}, std::pair{"B", &path_b}}) {
    auto traj = io::ReadTum((dir / "out" / "trajectories" / (std::string(name) + ".tum")).string());
    ASSERT_TRUE(traj.ok()) << name;
    ASSERT_EQ(traj->size(), 60u);
    EXPECT_LT((traj->front().pose.translation() - path->front().translation()).Norm(), 1e-3);
    EXPECT_LT((traj->back().pose.translation() - path->back().translation()).Norm(), 0.08) << name;
  }
}

// Pacing (replay_view.h) on a manual clock: the first scan starts the clock, later ones wait
// (t - t_first) / speed, times that go back do not wait, a long gap restarts the pace.
TEST(Replay, ThePacerHoldsDataTimeToTheSpeed) {
  ManualClock clock(100.0);
  ReplayPacer pacer({.speed = 2.0, .max_wait_s = 5.0}, clock);
  pacer.WaitUntil(10.0);
  EXPECT_NEAR(clock.NowS(), 100.0, 1e-12);
  pacer.WaitUntil(11.0);  // 1 data second at x2
  EXPECT_NEAR(clock.NowS(), 100.5, 1e-12);
  clock.Advance(0.2);  // the SLAM took its time: the next wait is shorter
  pacer.WaitUntil(12.0);
  EXPECT_NEAR(clock.NowS(), 101.0, 1e-12);
  pacer.WaitUntil(11.5);  // back in time (another robot's stamp): due at once
  EXPECT_NEAR(clock.NowS(), 101.0, 1e-12);
  pacer.WaitUntil(60.0);  // 24 s of waiting: a gap, not waited out
  EXPECT_NEAR(clock.NowS(), 101.0, 1e-12);
  pacer.WaitUntil(61.0);
  EXPECT_NEAR(clock.NowS(), 101.5, 1e-12);
  ManualClock fast;
  ReplayPacer unpaced({.speed = 0.0}, fast);
  unpaced.WaitUntil(0.0);
  unpaced.WaitUntil(1000.0);
  EXPECT_NEAR(fast.NowS(), 0.0, 1e-12);
}

// `manifold replay LOG --web PORT --speed X`: the page's viewer sees the replay at X times the
// log's time, the robot moving over the map, and the last view ended; the outputs are the ones
// of an unpaced replay, bit for bit.
TEST(Replay, APacedReplayIsShownInTheOperatorsPage) {
  const auto dir = testing::FreshTestDir("replay");
  const auto path = Drive(SE2(), 120);  // 24 s of scans, 0.2 s apart
  ASSERT_TRUE(io::WriteFileAtomically((dir / "log.clf").string(), CarmenLog(path)));
  OperatorViewOptions web;
  web.server.port = 0;
  web.server.token = "replay-token";
  OperatorView view(web);
  ASSERT_TRUE(view.Start().ok());
  ReplayOptions options;
  options.speed = 8.0;
  options.web = &view;
  Result<ReplaySummary> paced = Error{"not run", "test"};
  const auto t0 = std::chrono::steady_clock::now();
  double wall_s = 0.0;
  std::thread replay([&] {
    paced = Replay((dir / "log.clf").string(), (dir / "paced").string(), options);
    wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  });
  manifold::testing::MissionViewer viewer;
  ASSERT_TRUE(viewer.Connect(view.server().port(), "replay-token"));
  std::vector<double> xs, clocks;
  bool ended = false, mapped = false;
  while (!ended) {
    auto v = viewer.NextView(std::chrono::milliseconds(5000));
    if (!v) break;
    ended = v->ended;
    mapped = mapped || v->has_map;
    ASSERT_EQ(v->robots.size(), 1u);
    EXPECT_EQ(v->robots[0].name, "robot");
    if (v->robots[0].pose) xs.push_back(v->robots[0].pose->x());
    clocks.push_back(v->clock_s);
  }
  replay.join();
  view.Stop();
  ASSERT_TRUE(paced.ok()) << paced.error().Message();
  EXPECT_TRUE(ended);
  EXPECT_TRUE(mapped);
  // 23.8 s of data at x8: about 3 s (the viewer's views came 2 a second meanwhile).
  EXPECT_GT(wall_s, 23.8 / 8.0 * 0.95);
  EXPECT_LT(wall_s, 23.8 / 8.0 + 3.0);
  ASSERT_GE(xs.size(), 4u);
  EXPECT_GT(xs.back() - xs.front(), 5.0) << "the robot drives 9.5 m";
  EXPECT_TRUE(std::is_sorted(clocks.begin(), clocks.end()));
  EXPECT_NEAR(clocks.back(), 23.8, 0.05);
  ASSERT_TRUE(Replay((dir / "log.clf").string(), (dir / "fast").string(), {}).ok());
  for (const char* f : {"trajectory.tum", "graph.g2o", "map.pgm"}) {
    EXPECT_EQ(testing::ReadText(dir / "paced" / f), testing::ReadText(dir / "fast" / f)) << f;
  }
}

}  // namespace
}  // namespace manifold::station

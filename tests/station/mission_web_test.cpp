// The operator's live view of a real mission (issue 16): the simulator in this process on the
// testroom, a two-robot mission with its web server, and the tests' own WebSocket client as the
// operator. The views' robot poses must arrive and track the mission's outputs; a pause must
// stop the robot (its truth stands still, no drive command follows until resume); a goal must
// take the other robot there (its truth passes the point); a tag drop, an export and the end of
// the mission go through too, every action is in session.log, and the session log still
// replays to the same trajectories, bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <mutex>
#include <thread>

#include "io/session_log.h"
#include "io/tum.h"
#include "mission_viewer.h"
#include "sim_fixture.h"
#include "station/mission.h"
#include "station/operator_actions.h"
#include "station/replay.h"
#include "support/files.h"

// ThreadSanitizer: GDAL (under OpenCV's imread, used by config::LoadWorld) takes its locks in an
// order TSan reports as a potential deadlock; not manifold's code (as in mission_test.cpp).
extern "C" const char* __tsan_default_suppressions() { return "deadlock:libgdal.so\n"; }

namespace manifold::station {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using manifold::testing::MissionViewer;
using manifold::testing::SeenRobot;
using manifold::testing::SeenView;

constexpr const char* kToken = "operator-test-token";

using manifold::testing::StatusLines;

// Distance from p to the nearest point of a trajectory, among poses within [t0, t1].
double DistanceToPath(const std::vector<io::StampedPose>& path, geometry::Point2 p,
                      double t0 = -1e300, double t1 = 1e300) {
  double best = 1e300;
  for (const auto& s : path) {
    if (s.timestamp_s >= t0 && s.timestamp_s <= t1) {
      best = std::min(best, (s.pose.translation() - p).Norm());
    }
  }
  return best;
}

// How far the poses within [t0, t1] stray from the first of them.
double Spread(const std::vector<io::StampedPose>& path, double t0, double t1) {
  std::optional<geometry::Point2> first;
  double spread = 0.0;
  for (const auto& s : path) {
    if (s.timestamp_s < t0 || s.timestamp_s > t1) continue;
    if (!first) first = s.pose.translation();
    spread = std::max(spread, (s.pose.translation() - *first).Norm());
  }
  return spread;
}

TEST(MissionWeb, AViewerFollowsTheMissionAndItsActionsReachTheRobots) {
  const fs::path dir = manifold::testing::FreshTestDir("mission_web");
  manifold::testing::Simulator sim(4.0, (dir / "truth").string());

  OperatorViewOptions web;
  web.server.port = 0;
  web.server.token = kToken;
  OperatorView view(web);
  ASSERT_TRUE(view.Start().ok());

  MissionOptions o = manifold::testing::TestMission(sim.port(), dir / "out", 2,
                                                    1000.0);  // the operator ends it
  o.config.autosave_period_s = 0.0;  // outputs only when the operator exports, and at the end
  o.config.rfid_drop.enabled = false;  // the one tag is the operator's
  o.config.slam.online_every_nodes = 0;  // bit for bit below (mission_test.cpp says why)
  o.web = &view;
  StatusLines lines;
  o.status = lines.Sink();
  Result<MissionSummary> result = Error{"not run", "test"};
  std::thread mission([&] { result = RunMission(o); });

  MissionViewer viewer;
  ASSERT_TRUE(viewer.Connect(view.server().port(), kToken));
  struct Sample {
    std::string robot;
    geometry::SE2 pose;
  };
  std::vector<Sample> samples;
  std::optional<SeenView> last;
  auto next = [&]() -> bool {
    last = viewer.NextView(5s);
    if (!last) return false;
    for (const auto& r : last->robots) {
      if (r.pose) samples.push_back({r.name, *r.pose});
    }
    return true;
  };
  // The goal of the goto below, and how far it is from the nearer robot: the point of Robot2's
  // own trail farthest from both robots, back along a way that keeps clear of Robot1. Robot1
  // stands paused meanwhile, and a goal behind it is given up, rightly, once Robot2 has got
  // stuck against it three times (twice in a clean-clone CI run, with Robot1 paused in the
  // passage to a point of its own trail). Not near either start spot: no laser may have seen
  // the floor under a robot yet, and the planner rightly gives up a goal that its map shows
  // unknown ("operator goal unreachable").
  const auto goal_on_trail = [](const SeenView& v) {
    std::pair<std::optional<geometry::Point2>, double> out{std::nullopt, 0.0};
    const auto* r1 = v.Robot("Robot1");
    const auto* r2 = v.Robot("Robot2");
    if (r1 == nullptr || r2 == nullptr || !r1->pose || !r2->pose) return out;
    const geometry::Point2 at1 = r1->pose->translation(), at2 = r2->pose->translation();
    const auto near_start = [](const SeenRobot* r, geometry::Point2 p) {
      return !r->trail.empty() && (p - r->trail.front()).Norm() < 1.5;
    };
    // Newest first: the way back to a point is the part of the trail after it.
    for (auto it = r2->trail.rbegin(); it != r2->trail.rend(); ++it) {
      if ((*it - at1).Norm() < 1.0) break;  // farther back, the way passes Robot1
      if (near_start(r1, *it) || near_start(r2, *it)) continue;
      const double d = std::min((*it - at1).Norm(), (*it - at2).Norm());
      if (d > out.second) out = {*it, d};
    }
    return out;
  };
  // Both robots mapped for 8 simulated seconds, and Robot2 drove far enough for a goal (how far
  // it gets in 8 s depends on the machine's load).
  while (next() && !(last->clock_s > 8.0 && goal_on_trail(*last).second > 1.3) &&
         last->clock_s < 40.0) {
  }
  ASSERT_TRUE(last.has_value()) << lines.Get();
  EXPECT_TRUE(last->has_map);
  EXPECT_GT(viewer.maps(), 0u);

  // Pause Robot1.
  const std::uint64_t pause = viewer.Act(kToken, "pause", "Robot1");
  const double paused_at = sim.server().sim_time_s();
  while (next() && last->Robot("Robot1")->state != "paused") {
  }
  ASSERT_TRUE(last.has_value());
  EXPECT_EQ(viewer.Reply(pause).value_or("no reply"), "");

  // While it stands, send Robot2 back to a point it drove through, away from both.
  const auto [target, best] = goal_on_trail(*last);
  ASSERT_TRUE(target.has_value());
  EXPECT_GT(best, 1.0) << "Robot2's trail should reach away from both robots";
  const std::uint64_t go = viewer.Act(kToken, "goto", "Robot2", target);
  const double goal_at = sim.server().sim_time_s();
  bool going = false, reached = false;
  // How the goal ended: the mission's status says it once ("Robot2: operator goal reached",
  // "... unreachable", "... given up"); the view shows it only for 5 s of simulated time, which a
  // view at 2 Hz of wall time can miss on a loaded machine.
  const auto goal_end = [&] {
    const std::string text = lines.Get();
    const std::size_t at = text.find("Robot2: operator goal");
    return at == std::string::npos ? std::string("not seen")
                                   : text.substr(at, text.find('\n', at) - at);
  };
  for (int k = 0; k < 200 && next() && !reached; ++k) {
    const auto* r2 = last->Robot("Robot2");
    if (r2->state == "going to goal") {
      going = true;
      ASSERT_TRUE(r2->goal.has_value());
      EXPECT_NEAR(r2->goal->x, target->x, 0.01);
      EXPECT_NEAR(r2->goal->y, target->y, 0.01);
    }
    reached = going && goal_end() == "Robot2: operator goal reached";
    EXPECT_EQ(last->Robot("Robot1")->state, "paused");
    if (last->clock_s > 70.0) break;
  }
  EXPECT_TRUE(going);
  EXPECT_TRUE(reached) << "Robot2: " << last->Robot("Robot2")->state << " ("
                       << last->Robot("Robot2")->detail << "); the goal's end: " << goal_end();
  EXPECT_EQ(viewer.Reply(go).value_or("no reply"), "");
  const double resumed_at = sim.server().sim_time_s();
  const std::uint64_t resume = viewer.Act(kToken, "resume", "Robot1");
  for (int k = 0; k < 4; ++k) next();
  EXPECT_NE(last->Robot("Robot1")->state, "paused");

  // A tag now, the outputs now, then the end.
  const std::uint64_t tag = viewer.Act(kToken, "drop_tag", "Robot1");
  const std::uint64_t exported = viewer.Act(kToken, "export");
  for (int k = 0; k < 4; ++k) next();
  const std::uint64_t end = viewer.Act(kToken, "end_mission");
  bool ended = false;
  while (!ended && next()) ended = last->ended;
  mission.join();
  sim.Stop();
  view.Stop();
  EXPECT_TRUE(ended) << "the last view says the mission ended";
  for (auto id : {resume, tag, exported, end}) {
    EXPECT_EQ(viewer.Reply(id).value_or("no reply"), "") << id;
  }

  ASSERT_TRUE(result.ok()) << result.error().Message();
  EXPECT_EQ(result->stop_reason, "ended by the operator");
  EXPECT_GE(result->autosaves, 1u) << "the operator's export";
  EXPECT_NE(lines.Get().find("operator export"), std::string::npos);
  for (const auto& r : result->robots) EXPECT_EQ(r.scans_dropped, 0u) << r.name;
  ASSERT_EQ(result->robots.size(), 2u);
  EXPECT_EQ(result->robots[0].tags_released, 1u) << "the operator's tag";

  // The poses the viewer saw track the outputs' trajectories.
  std::map<std::string, std::vector<io::StampedPose>> out, truth;
  for (const char* name : {"Robot1", "Robot2"}) {
    auto o_path =
        io::ReadTum((dir / "out" / "trajectories" / (std::string(name) + ".tum")).string());
    auto t_path = io::ReadTum((dir / "truth" / (std::string(name) + ".tum")).string());
    ASSERT_TRUE(o_path.ok() && t_path.ok()) << name;
    out[name] = *o_path;
    truth[name] = *t_path;
  }
  std::map<std::string, std::vector<double>> offsets;
  for (const auto& s : samples) {
    offsets[s.robot].push_back(DistanceToPath(out[s.robot], s.pose.translation()));
  }
  for (auto& [name, d] : offsets) {
    std::sort(d.begin(), d.end());
    // Views come at 2 Hz of wall time: 20 over the ~10 s this mission takes at time-scale 4.
    ASSERT_GE(d.size(), 12u) << name << ": too few poses arrived";
    std::printf(
        "%s: %zu poses seen; distance to the output trajectory: median %.3f m, max %.3f m\n",
        name.c_str(), d.size(), d[d.size() / 2], d.back());
    // A live pose is the estimate before the later refits moved the trajectory: alone 0.004 to
    // 0.012 m here, 0.064 m beside the full suite on a loaded machine.
    EXPECT_LT(d[d.size() / 2], 0.10) << name;
    EXPECT_LT(d.back(), 0.25) << name;
  }

  // Paused: Robot1's truth stood still (after a second to brake) until the resume.
  const double spread = Spread(truth["Robot1"], paused_at + 1.0, resumed_at);
  std::printf(
      "Robot1 paused %.1f s (sim): its truth moved %.3f m; Robot2 reached the goal %.3f m "
      "away from its truth\n",
      resumed_at - paused_at, spread, DistanceToPath(truth["Robot2"], *target, goal_at));
  EXPECT_GT(resumed_at - paused_at, 3.0);
  EXPECT_LT(spread, 0.03);
  // The goal: Robot2's truth passed the point (the follower stops within 0.25 m).
  EXPECT_LT(DistanceToPath(truth["Robot2"], *target, goal_at), 0.35);

  // session.log: every action, in order, before the lines it caused; between pause and resume
  // Robot1 got exactly one command, the stop.
  auto actions = ReadSessionActions((dir / "out" / "session.log").string());
  ASSERT_TRUE(actions.ok());
  std::vector<std::string> recorded;
  for (const auto& a : *actions) recorded.push_back(web::FormatAction(a.action));
  ASSERT_EQ(recorded.size(), 6u);
  EXPECT_EQ(recorded[0], "pause Robot1");
  EXPECT_EQ(recorded[1].rfind("goto Robot2 ", 0), 0u);
  EXPECT_EQ(recorded[2], "resume Robot1");
  EXPECT_EQ(recorded[3], "drop_tag Robot1");
  EXPECT_EQ(recorded[4], "export");
  EXPECT_EQ(recorded[5], "end_mission");
  const std::string log = manifold::testing::ReadText(dir / "out" / "session.log");
  std::vector<std::string> robot1_commands;
  {
    // Lines between the pause and the resume comments.
    const std::size_t p = log.find(" pause Robot1\n");
    const std::size_t r = log.find(" resume Robot1\n");
    ASSERT_TRUE(p != std::string::npos && r != std::string::npos && p < r);
    std::size_t begin = log.find('\n', p) + 1;
    while (begin < r) {
      const std::size_t e = log.find('\n', begin);
      const std::string line = log.substr(begin, e - begin);
      if (line.find(" Robot1 > DRIVE") != std::string::npos) robot1_commands.push_back(line);
      begin = e + 1;
    }
  }
  ASSERT_EQ(robot1_commands.size(), 1u);
  EXPECT_NE(robot1_commands[0].find("{Left 0"), std::string::npos) << robot1_commands[0];
  EXPECT_NE(robot1_commands[0].find("{Right 0"), std::string::npos) << robot1_commands[0];
  const std::size_t drop = log.find(" drop_tag Robot1\n");
  ASSERT_NE(drop, std::string::npos);
  const std::size_t release = log.find("Robot1 > SET {Type RFIDReleaser}", drop);
  EXPECT_NE(release, std::string::npos);

  // The actions do not disturb the replay: the same trajectories, bit for bit.
  ReplayOptions ro;
  ro.config = o.config.slam;
  auto replayed = Replay((dir / "out" / "session.log").string(), (dir / "replay").string(), ro);
  ASSERT_TRUE(replayed.ok()) << replayed.error().Message();
  EXPECT_EQ(replayed->lines_skipped, 0u);
  for (const char* f : {"trajectories/Robot1.tum", "trajectories/Robot2.tum"}) {
    EXPECT_EQ(manifold::testing::ReadText(dir / "out" / f),
              manifold::testing::ReadText(dir / "replay" / f))
        << f;
  }
}

}  // namespace
}  // namespace manifold::station

// The fault suite of issue 13: a real station mission against the tests' scripted hostile server
// (hostile_server.h), one case per hostile row of the issue. Every case starts with 1 s of
// healthy readings (the robot stands in a small room), then turns hostile, and asserts: no
// crash; no wheel command other than a stop in effect later than stall_after_s (plus slack)
// after the last good scan; a clear state (stalled or not spawned, readings refused counted);
// the mission ended by its duration or by its wall bound; and its session.log replays, with
// nothing far from the room in the graph.
#include "hostile_server.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "sim_fixture.h"
#include "station/mission.h"
#include "station/replay.h"
#include "station/stream_decoder.h"
#include "support/files.h"
#include "usarsim/messages.h"

namespace manifold::station {
namespace {

namespace fs = std::filesystem;
using testing::GoodTick;
using testing::HostileOptions;
using testing::LaserLine;
using testing::OdometryLine;
using testing::RoomLaserLine;
using testing::RoomRanges;
using testing::ScriptLine;
using testing::StaLine;

constexpr int kHostileFrom = 10;    // ticks of healthy readings first (1 s of server time)
constexpr double kDurationS = 6.0;  // sim s; the server runs at 2 sim s per wall s
constexpr double kStallAfterS = 1.0;

// MANIFOLD_HOSTILE_FLOOD: 31k-beam lines per tick of the flood case (default 4); the RSS script
// (scripts/hostile_rss.sh) raises it. MANIFOLD_HOSTILE_DURATION_S: the missions' sim duration.
int FloodPerTick() {
  const char* v = std::getenv("MANIFOLD_HOSTILE_FLOOD");
  return v != nullptr && std::atoi(v) > 0 ? std::atoi(v) : 4;
}
double DurationS() {
  const char* v = std::getenv("MANIFOLD_HOSTILE_DURATION_S");
  return v != nullptr && std::atof(v) > 0.0 ? std::atof(v) : kDurationS;
}

// A script that is healthy for kHostileFrom ticks, then plays `hostile`.
testing::HostileScript After(testing::HostileScript hostile) {
  return [hostile](int tick, double t, std::vector<ScriptLine>& out) {
    if (tick < kHostileFrom) return GoodTick(tick, t, out);
    hostile(tick, t, out);
  };
}

// The healthy tick with the laser line replaced (every other tick).
testing::HostileScript BadLaser(std::string (*laser)(double)) {
  return After([laser](int tick, double t, std::vector<ScriptLine>& out) {
    out.push_back({StaLine(t)});
    if (tick % 2 == 0) out.push_back({laser(t)});
    out.push_back({OdometryLine(t)});
  });
}

struct HostileCase {
  const char* name;
  HostileOptions server;
  bool stalls = false;          // the watchdog must stop the robot
  std::string status_says;      // a status line says this ("" none asked)
  std::size_t min_refused = 0;  // readings refused at least
  bool none_refused = false;    // ... or none at all
  std::string stop_reason;      // "" either the duration or the wall-clock limit
};

std::vector<HostileCase> Cases() {
  std::vector<HostileCase> cases;
  const auto add = [&](HostileCase c) { cases.push_back(std::move(c)); };
  HostileOptions s;
  // Odometry a million metres away (with good scans): refused, nothing far in the graph.
  s.script = After([](int tick, double t, std::vector<ScriptLine>& out) {
    out.push_back({StaLine(t)});
    if (tick % 2 == 0) out.push_back({RoomLaserLine(t), true});
    out.push_back({OdometryLine(t, 1e6, 0.0)});
  });
  add({"OdometryAMillionMetresAway", s, false, "", 5, false, "duration"});
  // A laser mount 5 km ahead: the GEO is refused, the scans are used without it.
  s = {};
  s.laser_geo =
      "GEO {Type RangeScanner} {Name Scanner1} {Location 5000.00,0.00,-0.20} "
      "{Orientation 0.00,0.00,0.00}{Mount P2AT}";
  s.script = [](int tick, double t, std::vector<ScriptLine>& out) {
    GoodTick(tick, t, out);
    // Held while the mount is unanswered, until kMaxHeldScans (25) are: then used without it.
    for (auto& l : out) l.good_scan = l.good_scan && tick >= 2 * (StreamDecoder::kMaxHeldScans - 1);
  };
  // The decoder holds the readings while the laser's GEO is unanswered (stream_decoder.h), and
  // a refused one is none: the robot is stalled, and says why, until the decoder gives up
  // waiting (25 scans) and the robot drives on.
  add({"ALaserMountFiveKilometresAway", s, true, "laser mount 5000.00 m", 1, false, "duration"});
  // NaN ranges: the line does not decode (a malformed line, counted as such).
  s = {};
  s.script = BadLaser([](double t) {
    std::string r = RoomRanges(0.0174, 3.1415);
    r.replace(r.find(','), 1, ",nan,");  // one more beam: make it the room's count again
    r.erase(r.rfind(','));
    return LaserLine(t, "0.0174", "3.1415", r);
  });
  add({"NaNRanges", s, true, "malformed lines", 0, false, "duration"});
  // Ranges far beyond the scanner's MaxRange (CONF: 20 m).
  s = {};
  s.script = BadLaser([](double t) {
    std::string r = RoomRanges(0.0174, 3.1415);
    r.replace(0, r.find(','), "1000000.00");
    return LaserLine(t, "0.0174", "3.1415", r);
  });
  add({"RangesFarBeyondMaxRange", s, true, "outside [-1, 21.05] m", 5, false, "duration"});
  // Half the beams FOV and Resolution promise.
  s = {};
  s.script = BadLaser(
      [](double t) { return LaserLine(t, "0.0174", "3.1415", RoomRanges(0.0348, 3.1415)); });
  add({"BeamCountMismatch", s, true, "stalled, stopped", 5, false, "duration"});
  // The server's time runs backwards from the hostile tick on.
  s = {};
  s.script = After([](int tick, double t, std::vector<ScriptLine>& out) {
    const double back = t - 2.0 * (tick - kHostileFrom + 1) * 0.1;
    GoodTick(tick, back, out);
    for (auto& l : out) l.good_scan = false;
  });
  add({"TimeGoingBackwards", s, true, "is before the last reading", 5, false, "wall-clock limit"});
  // A +1e7 s jump of the server's clock: a few readings refused, then the new clock followed;
  // the mission goes on to its duration, not ended by the jump.
  s = {};
  s.script =
      After([](int tick, double t, std::vector<ScriptLine>& out) { GoodTick(tick, t + 1e7, out); });
  add({"ClockJumpsBy1e7Seconds", s, false, "jumped", 1, false, "duration"});
  // Silent after INIT: not spawned, asked again, the wall bound ends the mission.
  s = {};
  s.script = nullptr;
  add({"StallAfterInit", s, true, "did not spawn", 0, true, "wall-clock limit"});
  // A server that sends INIT lines among good readings: no new track.
  s = {};
  s.script = [](int tick, double t, std::vector<ScriptLine>& out) {
    GoodTick(tick, t, out);
    if (tick % 5 == 3)
      out.push_back({"INIT {ClassName USARBot.P2AT} {Name Robot1} {Start Start1}"});
  };
  add({"ServerSendsInitLines", s, false, "", 0, true, "duration"});
  // A flood of 31k-beam lines (each under the 64 KiB line limit).
  s = {};
  s.script = After([](int, double t, std::vector<ScriptLine>& out) {
    out.push_back({StaLine(t)});
    std::string ones;
    for (int i = 0; i < 31416; ++i) ones += i > 0 ? ",1" : "1";
    for (int k = 0; k < FloodPerTick(); ++k)
      out.push_back({LaserLine(t, "0.0001", "3.1415", ones)});
    out.push_back({OdometryLine(t)});
  });
  // Either end: a flood faster than the station decodes holds the server back (TCP), and its
  // clock with it, until the wall bound (scripts/hostile_rss.sh at 50 MB/s).
  add({"A31kBeamLaserFlood", s, true, "stalled, stopped", 5, false, ""});
  // A 0.25 degree laser as our simulator describes it (Resolution truncated to 0.0043): 721
  // beams, all good.
  s = {};
  s.laser_conf =
      "CONF {Type RangeScanner} {Name Scanner1} {MaxRange 20.0000} {MinRange 0.1000} "
      "{Resolution 0.0043} {Fov 3.1415} {Panning True} {Tilting False}";
  s.script = [](int tick, double t, std::vector<ScriptLine>& out) {
    out.push_back({StaLine(t)});
    if (tick % 2 == 0) {
      const std::string r = RoomRanges(3.14159265358979 / 720.0, 3.14159265358979);
      out.push_back({LaserLine(t, "0.0043", "3.1415", r), true});
    }
    out.push_back({OdometryLine(t)});
  };
  add({"AQuarterDegreeLaserWithTruncatedResolution", s, false, "", 0, true, "duration"});
  return cases;
}

// Its name, for gtest's and ctest's listings (not the bytes of the case).
void PrintTo(const HostileCase& c, std::ostream* os) { *os << c.name; }

class HostileServerTest : public ::testing::TestWithParam<HostileCase> {};

// Checks that no wheel command but a stop is in effect more than `window_s` after the latest
// good scan (wall s of the server; before the first, after `init_s`), and that the last one is a
// stop. Returns whether the station drove the robot at all (else the check proves little).
bool ExpectNoBlindDriving(const std::vector<testing::ReceivedLine>& received,
                          const std::vector<double>& good_s, double init_s, double window_s) {
  bool moving = false, drove = false;  // the wheel command in effect; any so far
  std::size_t next_good = 0;
  double latest_good = init_s;
  for (const auto& r : received) {
    while (next_good < good_s.size() && good_s[next_good] <= r.wall_s) {
      latest_good = good_s[next_good++];
    }
    auto m = usarsim::Decode(r.line);
    const auto* d = m ? std::get_if<usarsim::Drive>(&*m) : nullptr;
    if (d == nullptr) continue;
    moving = std::abs(d->left) > 1e-9 || std::abs(d->right) > 1e-9;
    drove = drove || moving;
    if (moving) {
      EXPECT_LE(r.wall_s - latest_good, window_s)
          << "driving at " << r.wall_s << " s, the latest good scan at " << latest_good
          << " s: " << r.line;
    }
  }
  EXPECT_FALSE(moving) << "the last wheel command is not a stop";
  return drove;
}

// The longest wall time without a good scan, from the first INIT to the last line received.
double LongestGapS(const std::vector<double>& good_s, double init_s, double end_s) {
  double gap = 0.0, last = init_s;
  for (const double t : good_s) {
    gap = std::max(gap, t - last);
    last = t;
  }
  return std::max(gap, end_s - last);
}

TEST_P(HostileServerTest, StationStopsTheRobotSaysWhyEndsAndItsLogReplays) {
  const HostileCase& c = GetParam();
  const double slowdown = testing::TestSlowdown();
  HostileOptions server = c.server;
  server.tick_wall_s *= slowdown;
  testing::HostileServer fake(server);
  ASSERT_NE(fake.port(), 0);
  const fs::path dir = testing::FreshTestDir("hostile");
  MissionOptions o = testing::TestMission(fake.port(), dir / "out", 1, DurationS());
  o.config.stall_after_s = kStallAfterS;
  o.config.max_wall_s = (DurationS() / 2.0 + 1.5) * slowdown;
  o.startup_timeout_s = 10.0;
  testing::StatusLines lines;
  o.status = lines.Sink();
  auto result = RunMission(o);
  fake.Stop();
  ASSERT_TRUE(result.ok()) << result.error().Message();
  const std::string text = lines.Get();
  ASSERT_EQ(result->robots.size(), 1u);
  const RobotSummary& r = result->robots[0];
  std::printf("%s: %s after %.1f sim s, %.1f wall s; scans %zu, refused %zu, stalls %zu, %s\n",
              c.name, result->stop_reason.c_str(), result->sim_duration_s, result->wall_time_s,
              r.scans_processed, r.readings_refused, r.stalls, r.final_state.c_str());

  // Never driving for longer than stall_after_s (and slack: the control loop, the plan period)
  // past the latest good scan, or the INIT before any.
  const double init_s = fake.FirstInitS();
  ASSERT_GE(init_s, 0.0) << "the station never sent INIT";
  const double window_s = kStallAfterS + 0.5 * slowdown;
  const auto received = fake.Received();
  ASSERT_FALSE(received.empty());
  const auto good = fake.GoodScanTimes();
  const bool drove = ExpectNoBlindDriving(received, good, init_s, window_s);
  if (c.stalls) {  // else the check above could not fail
    EXPECT_GT(LongestGapS(good, init_s, received.back().wall_s), window_s + 0.5)
        << "the mission never went long enough without a good scan for a stop to be due";
  }
  if (!good.empty()) {
    EXPECT_TRUE(drove) << "the station never drove the robot: the stop proves nothing";
  }

  // A clear state.
  if (c.stalls) {
    EXPECT_GE(r.stalls, 1u) << text;
  }
  if (!c.stalls) {
    EXPECT_EQ(r.stalls, 0u) << text;
  }
  if (!c.status_says.empty()) {
    EXPECT_NE(text.find(c.status_says), std::string::npos) << text;
  }
  EXPECT_GE(r.readings_refused, c.min_refused);
  if (c.none_refused) {
    EXPECT_EQ(r.readings_refused, 0u);
  }
  EXPECT_LE(r.tracks, 1u) << "a server's lines started a new track";

  // Ended by its duration or its wall bound, the mission's clock not thrown by the server's.
  if (!c.stop_reason.empty()) {
    EXPECT_EQ(result->stop_reason, c.stop_reason) << text;
  }
  EXPECT_LE(result->sim_duration_s, DurationS() + 2.0);
  if (result->stop_reason == "duration") {
    EXPECT_GE(result->sim_duration_s, DurationS());
  }

  // The session log stays small whatever the server sends: of the lines the station refused
  // or could not parse it records at most 20 per 5 s (record_budget.h). The flood's 31k-beam
  // lines (63 KB each, 4 per tick) wrote 13.9 MB in this 6 s mission before, 411 MB in 17 s at the
  // RSS script's 40 per tick.
  const auto log_bytes = std::filesystem::file_size(dir / "out" / "session.log");
  EXPECT_LT(log_bytes, 4u << 20) << "session.log of " << log_bytes << " bytes";

  // The session log replays (to no scan at all only when the live mission had none), and
  // nothing of it lies far from the room.
  ReplayOptions ro;
  ro.config = o.config.slam;
  auto replayed = Replay((dir / "out" / "session.log").string(), (dir / "replay").string(), ro);
  if (r.scans_processed == 0) {
    ASSERT_FALSE(replayed.ok());
    EXPECT_NE(replayed.error().Message().find("no laser scans"), std::string::npos)
        << replayed.error().Message();
    return;
  }
  ASSERT_TRUE(replayed.ok()) << replayed.error().Message();
  if (r.scans_dropped == 0) {
    EXPECT_EQ(replayed->scans, r.scans_processed);
  }
  ASSERT_NE(replayed->graph, nullptr);
  replayed->graph->ForEachNode([&](const graph::Node& n) {
    EXPECT_LT(n.world_T_node.translation().Norm(), 10.0) << "a node far from the room";
  });
}

INSTANTIATE_TEST_SUITE_P(Issue13, HostileServerTest, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<HostileCase>& info) {
                           return std::string(info.param.name);
                         });

}  // namespace
}  // namespace manifold::station

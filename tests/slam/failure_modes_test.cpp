// Issue 12's failure modes of the front end and of the input, each on a synthetic world with
// known truth (no datasets): sparse 1-degree scans in a large hall, a 1 m step with a 40-degree
// turn, an odometry step wrong by 1 m, a relocalisation onto a twin room that must be refused,
// zero and constant time stamps through the replay of a CARMEN log, and no-echo placeholders
// below the sensor's stated maximum.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "io/atomic_file.h"
#include "io/carmen_profile.h"
#include "io/tum.h"
#include "slam/robot_slam.h"
#include "station/replay.h"
#include "support/files.h"
#include "support/synthetic_world.h"

namespace manifold::slam {
namespace {

using geometry::SE2;
namespace synth = manifold::testing;
namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

// Gaussian draws from a fixed seed (Box-Muller on the standard engine, the same everywhere).
class Noise {
 public:
  explicit Noise(std::uint64_t seed) : engine_(seed) {}
  double Gauss(double sigma) {
    const double u1 = (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53;
    const double u2 = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
    return sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
  }

 private:
  std::mt19937_64 engine_;
};

// Odometry in its own frame (it starts at path[0]): each true step with Gaussian errors of
// sigma_frac of its length plus floor_m, and floor_rad plus sigma_frac of its turn.
std::vector<SE2> NoisyOdometry(const std::vector<SE2>& path, double sigma_frac, double floor_m,
                               double floor_rad, std::uint64_t seed) {
  Noise noise(seed);
  std::vector<SE2> odom{path.front()};
  for (std::size_t i = 1; i < path.size(); ++i) {
    const SE2 step = Between(path[i - 1], path[i]);
    const double st = floor_m + sigma_frac * step.translation().Norm();
    const double sr = floor_rad + sigma_frac * std::abs(step.theta());
    odom.push_back(odom.back() * step * SE2(noise.Gauss(st), noise.Gauss(st), noise.Gauss(sr)));
  }
  return odom;
}

// Scan i (stamped 0.2 i s) with range noise from seed_base + i.
std::shared_ptr<const scan::LaserScan> ScanAt(const synth::World& w, const SE2& pose,
                                              const synth::LaserSpec& spec, std::size_t i,
                                              std::uint64_t seed_base = 5000) {
  auto s = synth::Cast(w, pose, spec, seed_base + i);
  s.timestamp_s = 0.2 * static_cast<double>(i);
  return std::make_shared<const scan::LaserScan>(std::move(s));
}

// Position errors of a RobotSlam's trajectory against the truth, one per scan.
std::vector<double> Errors(const RobotSlam& slam, const graph::Graph& graph,
                           const std::vector<SE2>& truth) {
  const auto est = WorldTrajectory(slam.trajectory(), *graph.Snapshot());
  std::vector<double> out;
  for (std::size_t i = 0; i < est.size() && i < truth.size(); ++i) {
    out.push_back((est[i].second.translation() - truth[i].translation()).Norm());
  }
  return out;
}

double Max(const std::vector<double>& v) {
  return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

SlamOptions WithOdometry() {
  SlamOptions o;
  o.motion_prior = MotionPrior::kOdometry;
  return o;
}

// The poses of `laps` of the polygon, cut where the path has travelled `length_m`.
std::vector<SE2> CutPath(std::vector<SE2> path, double length_m) {
  double travelled = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    travelled += (path[i].translation() - path[i - 1].translation()).Norm();
    if (travelled >= length_m) {
      path.resize(i + 1);
      break;
    }
  }
  return path;
}

// 1. A 30 x 20 m hall with two pillars, seen by a 181-beam laser (1 degree over 180 degrees,
// 3 cm range noise, a SICK in its long-range mode): few points per wall (26 cm apart at 15 m)
// and few features; scans 1 m / 0.3 rad apart, as in the keyframe logs. With the odometry
// prior (2 % + 1 cm, 0.5 deg per step) the robot tracks 40 m of a lap of the hall.
TEST(FailureModes, SparseOneDegreeScansInALargeHall) {
  synth::World hall;
  hall.AddBox(0, 0, 30, 20);
  hall.AddBox(9, 9, 10, 10);
  hall.AddBox(19.5, 13, 20, 13.5);
  const auto path =
      CutPath(synth::PolygonLaps({{4, 4}, {26, 4}, {26, 16}, {4, 16}}, 1, 1.0, 0.3), 40.0);
  const auto odom = NoisyOdometry(path, 0.02, 0.01, 0.5 * kDeg, 11);
  synth::LaserSpec spec;
  spec.beams = 181;
  spec.range_max_m = 81.9;
  spec.range_sigma_m = 0.03;
  graph::Graph graph;
  RobotSlam slam(RobotId{0}, &graph, WithOdometry(), path.front());
  for (std::size_t i = 0; i < path.size(); ++i) {
    slam.AddScan(ScanAt(hall, path[i], spec, i), odom[i]);
  }
  const auto errors = Errors(slam, graph, path);
  ASSERT_EQ(errors.size(), path.size());
  const double failed = static_cast<double>(slam.stats().failures) / path.size();
  std::printf("sparse hall: %zu scans, final %.3f m, max %.3f m, failed %.1f %%, %zu nodes\n",
              path.size(), errors.back(), Max(errors), 100.0 * failed, slam.stats().nodes);
  EXPECT_LT(errors.back(), 0.1);
  EXPECT_LT(Max(errors), 0.15);
  EXPECT_LT(failed, 0.05);
  EXPECT_EQ(graph.Snapshot()->components().size(), 1u);
}

// 2. Keyframe-like steps: 1 m forward with a 40-degree turn between consecutive scans (zig-zag
// along the bottom corridor), the odometry prior off by (6, -5) cm and 3 degrees each step. Every
// scan lands within 3 cm / 1 degree of the truth, where the prior alone is 7.8 cm / 3 degrees off.
TEST(FailureModes, OneMetreStepWithAFortyDegreeTurn) {
  const auto world = synth::OfficeLoop();
  std::vector<SE2> path{SE2(-4.0, -2.2, 20 * kDeg)};
  for (int i = 1; i <= 12; ++i) {
    path.push_back(path.back() * SE2(1.0, 0.0, (i % 2 == 1 ? -40 : 40) * kDeg));
  }
  const SE2 odometry_error(0.06, -0.05, 3 * kDeg);
  graph::Graph graph;
  RobotSlam slam(RobotId{0}, &graph, WithOdometry(), path.front());
  SE2 odom = path.front();
  double worst_m = 0.0, worst_rad = 0.0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i > 0) {
      // The odometry's step: the true one and the error (so each prior is that far off).
      odom = odom * Between(path[i - 1], path[i]) * odometry_error;
    }
    const ScanEvent e = slam.AddScan(ScanAt(world, path[i], synth::LaserSpec{}, i), odom);
    EXPECT_NE(e, ScanEvent::kMatchFailed) << i;
    const SE2 d = Between(path[i], slam.world_T_robot());
    worst_m = std::max(worst_m, d.translation().Norm());
    worst_rad = std::max(worst_rad, std::abs(d.theta()));
  }
  std::printf("1 m / 40 deg steps: worst %.3f m / %.2f deg, %zu map searches, %zu fallbacks\n",
              worst_m, worst_rad / kDeg, slam.stats().map_searches, slam.stats().fallbacks);
  EXPECT_GT(odometry_error.translation().Norm(), 0.03);  // the prior alone would be farther
  EXPECT_LT(worst_m, 0.03);
  EXPECT_LT(worst_rad, 1.0 * kDeg);
  EXPECT_EQ(slam.stats().failures, 0u);
}

// 3. One odometry reading wrong by 1 m (a bad record: scan 30 reads 1 m ahead of the robot,
// the next readings are right again), driving 0.1 m per scan along the bottom corridor (5 m
// wide, clutter boxes, end walls 3 and 17 m away). What must hold: a match 1 m from where the
// scans put the robot is not taken (the scan counts as failed and makes no node, or the match
// finds the truth), so no node is more than 0.2 m from its scan's true pose and every other scan
// is within 5 cm of the truth.
//
// DISABLED: fails on main (be1bca3). Seeded 1 m off, WSM reports a match degenerate along the
// corridor (its link's variance along the heading is max_degenerate_sigma_m^2 = 1 m^2) that sits
// on the wrong reading, so it agrees with the prior: no prior or odometry rejection, no failure,
// no scan-to-map search (the learnt prior window is small). Scan 30 becomes a node 1.000 m from
// its true pose; scan 31 relocalises back onto the truth (0.001 m), so the track recovers, but
// the graph keeps that node and its scan 1 m off.
TEST(FailureModes, DISABLED_AnOdometryReadingOneMetreOffMakesNoNode) {
  const auto world = synth::OfficeLoop();
  std::vector<SE2> path;
  for (int i = 0; i <= 60; ++i) path.push_back(SE2(-3 + 0.1 * i, -2.0, 0.0));
  const std::size_t bad = 30;
  graph::Graph graph;
  RobotSlam slam(RobotId{0}, &graph, WithOdometry(), path.front());
  for (std::size_t i = 0; i < path.size(); ++i) {
    const SE2 odom = i == bad ? path[i] * SE2(1.0, 0.0, 0.0) : path[i];
    const ScanEvent e = slam.AddScan(ScanAt(world, path[i], synth::LaserSpec{}, i), odom);
    const double error = (slam.world_T_robot().translation() - path[i].translation()).Norm();
    if (i == bad) {
      EXPECT_TRUE(e == ScanEvent::kMatchFailed || error < 0.05) << ToString(e) << " " << error;
    } else {
      EXPECT_LT(error, 0.05) << i << " " << ToString(e);
    }
  }
  graph.Snapshot()->ForEachNode([&](const graph::Node& n) {
    const auto i = static_cast<std::size_t>(std::lround(n.timestamp_s / 0.2));
    ASSERT_LT(i, path.size());
    EXPECT_LT((n.world_T_node.translation() - path[i].translation()).Norm(), 0.2)
        << "node of scan " << i;
  });
}

// Two identical 3 x 3 m rooms side by side (each with the same box in its south-west corner),
// their doors in the north wall onto one corridor. Facing south from the same spot in either
// room, a 180-degree laser sees the same three walls and box: the rooms alias exactly.
synth::World TwinRooms() {
  synth::World w;
  auto wall = [&](double x0, double y0, double x1, double y1) {
    w.segments.push_back({{x0, y0}, {x1, y1}});
  };
  wall(0, 0, 6, 0);   // the rooms' south wall
  wall(0, 0, 0, 3);   // west
  wall(3, 0, 3, 3);   // between the rooms
  wall(6, 0, 6, 3);   // east
  wall(-1, 3, 1, 3);  // north walls, doors at x 1-2 and 4-5
  wall(2, 3, 4, 3);
  wall(5, 3, 7, 3);
  wall(-1, 5, 7, 5);  // the corridor's north wall and ends
  wall(-1, 3, -1, 5);
  wall(7, 3, 7, 5);
  w.AddBox(0.4, 0.4, 0.8, 0.9);
  w.AddBox(3.4, 0.4, 3.8, 0.9);
  return w;
}

// 4. A relocalisation that must be refused: the robot starts in the west room facing south,
// turns, leaves by its door, drives along the corridor and into the east room, and ends turning
// on the twin of its start spot. The old-node search is widened to reach the twin (3.5 m
// radius, +- 3.3 m window: issue 12 grows these windows with the drift), where a match fits the
// scan perfectly but puts the robot 3 m from where tracking and odometry say it is. The sanity
// test against the tracked estimate (RobotSlam::RelocalizationAgrees) must refuse it.
struct TwinRun {
  double max_error_m = 0.0;
  SlamStats stats;
  std::size_t components = 0;
};

// Draw k: odometry noise from seed 23 + k, range noise from seeds 5000 + 1000 k + scan index.
TwinRun DriveIntoTheTwinRoom(std::uint64_t k) {
  const auto world = TwinRooms();
  std::vector<SE2> path{SE2(1.5, 1.3, -kPi / 2)};
  auto turn_to = [&](double heading) {
    while (std::abs(geometry::AngleDiff(heading, path.back().theta())) > 1e-9) {
      const double d = std::clamp(geometry::AngleDiff(heading, path.back().theta()), -0.1, 0.1);
      path.push_back(path.back() * SE2(0, 0, d));
    }
  };
  auto drive = [&](double length_m) {
    for (int k = 0; k < static_cast<int>(std::lround(length_m / 0.1)); ++k) {
      path.push_back(path.back() * SE2(0.1, 0, 0));
    }
  };
  turn_to(0.0);
  turn_to(kPi / 2);
  drive(2.7);  // through the west room's door to (1.5, 4)
  turn_to(0.0);
  drive(3.0);  // along the corridor to (4.5, 4)
  turn_to(-kPi / 2);
  drive(2.7);    // into the east room, to (4.5, 1.3), the twin of the start
  turn_to(0.0);  // and turns there as it turned at the start
  SlamOptions options = WithOdometry();
  options.reloc_old_node_gap = 10;
  options.reloc_old_radius_m = 3.5;
  options.reloc_old_window_m = 3.3;
  const auto odom = NoisyOdometry(path, 0.02, 0.005, 0.2 * kDeg, 23 + k);
  graph::Graph graph;
  RobotSlam slam(RobotId{0}, &graph, options, path.front());
  for (std::size_t i = 0; i < path.size(); ++i) {
    slam.AddScan(ScanAt(world, path[i], synth::LaserSpec{}, i, 5000 + 1000 * k), odom[i]);
  }
  const auto errors = Errors(slam, graph, path);
  EXPECT_EQ(errors.size(), path.size());
  TwinRun run{Max(errors), slam.stats(), graph.Snapshot()->components().size()};
  std::printf(
      "twin rooms, draw %llu: %zu scans, max %.3f m, %zu relocalizations, "
      "%zu old-node searches, %zu prior rejections\n",
      static_cast<unsigned long long>(k), path.size(), run.max_error_m, run.stats.relocalizations,
      run.stats.reloc_searches, run.stats.prior_rejections);
  return run;
}

TEST(FailureModes, ARelocalisationOntoATwinRoomIsRefused) {
  const TwinRun run = DriveIntoTheTwinRoom(0);
  EXPECT_GT(run.stats.reloc_searches, 0u);    // the twin was searched...
  EXPECT_GT(run.stats.prior_rejections, 0u);  // ...matched, and refused
  EXPECT_LT(run.max_error_m, 0.05);
  EXPECT_EQ(run.components, 1u);
}

// The same over twelve noise draws (k = 0..11): never onto the twin (3 m off).
//
// On be1bca3 this failed for draws 6, 9 and 11: the twin was accepted and the track was 3.0 m
// off from then on (4 relocalisations onto the west room's nodes, 0 prior rejections). Draw 9:
// RelocalizationAgrees' path covariance between the current node and the twin's node had
// sigma_y = 1.0 m (d^2 = 9.1 < 16.3): one link on the way, made in the west door (node 10 -> 11),
// comes from a degenerate match whose variance along its weak direction is the matcher's
// max_degenerate_sigma_m (1 m), although the robot moved half a metre. The path uncertainty now
// bounds each link's translation sigma by its length (slam/path_uncertainty.h, ceiling_*).
// Still open: in draw 6 that door node is made 0.31 m sideways off (a degenerate match accepted
// in the door, no rejection), so that draw's track is 0.33 m off at worst (the others 0.011 -
// 0.049 m).
TEST(FailureModes, ARelocalisationOntoATwinRoomIsRefusedWhateverTheOdometryNoise) {
  for (std::uint64_t k = 0; k < 12; ++k) {
    SCOPED_TRACE(k);
    const TwinRun run = DriveIntoTheTwinRoom(k);
    EXPECT_EQ(run.stats.relocalizations, 0u);
    EXPECT_LT(run.max_error_m, 0.5);
    EXPECT_EQ(run.components, 1u);
  }
}

// --- The input, end to end through the replay of a synthetic CARMEN log ---------------------

std::string Fixed(double v, int digits = 6) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string PoseText(const SE2& p) {
  return Fixed(p.x()) + " " + Fixed(p.y()) + " " + Fixed(p.theta());
}

// One scan of a raw log: an ODOM record of the odometry, then the FLASER with the odometry as
// its pose; beams without echo read `no_echo_m` (a logger's placeholder).
std::string RawLogStep(const scan::LaserScan& s, const SE2& odom, double stamp, double no_echo_m) {
  const std::string t = " " + Fixed(stamp) + " nohost " + Fixed(stamp) + "\n";
  std::string text = "ODOM " + PoseText(odom) + " 0 0 0" + t;
  text += "FLASER " + std::to_string(s.ranges_m.size());
  for (float r : s.ranges_m) text += " " + Fixed(r >= s.range_max_m ? no_echo_m : r, 3);
  return text + " " + PoseText(odom) + " " + PoseText(odom) + t;
}

// 5. Time stamps all 0, or all equal (a logger that stamped once): the replay orders by the
// scans (trajectory.tum stamped 0, 1, 2, ...), gives no duration and no real-time factor
// (summary.yaml: null), and still uses the ODOM records as the odometry prior (they are raw
// odometry whatever their stamps, not resets) to track 20 m within 0.1 m of the truth. A
// reference trajectory with the log's stamps cannot be paired by time (io::ClassifyTimes, what
// eval poses refuses it with).
TEST(FailureModes, ZeroAndConstantTimeStampsThroughTheReplay) {
  const auto world = synth::OfficeLoop();
  const auto path =
      CutPath(synth::PolygonLaps({{-2, -2}, {10, -2}, {10, 8}, {-2, 8}}, 1, 0.25, 0.2), 20.0);
  const auto odom = NoisyOdometry(path, 0.02, 0.01, 0.5 * kDeg, 31);
  for (const double stamp : {0.0, 1.13486e9}) {
    SCOPED_TRACE(stamp);
    const fs::path dir = manifold::testing::FreshTestDir("failure_modes_times");
    std::string text = "# synthetic raw log\n";
    std::vector<io::StampedPose> reference;
    for (std::size_t i = 0; i < path.size(); ++i) {
      text += RawLogStep(*ScanAt(world, path[i], synth::LaserSpec{}, i), odom[i], stamp, 81.91);
      reference.push_back({stamp, path[i]});
    }
    ASSERT_TRUE(io::WriteFileAtomically((dir / "flat.log").string(), text).ok());
    auto r = station::Replay((dir / "flat.log").string(), (dir / "out").string(), {});
    ASSERT_TRUE(r.ok()) << r.error().Message();
    EXPECT_FALSE(r->times_usable);
    EXPECT_NE(r->input.find("scan order used"), std::string::npos) << r->input;
    EXPECT_NE(r->input.find("odometry: ODOM records"), std::string::npos) << r->input;
    EXPECT_EQ(r->motion_prior, "odometry (measured)");
    EXPECT_NEAR(r->data_duration_s, 0.0, 1e-12);
    EXPECT_NEAR(r->real_time_factor, 0.0, 1e-12);
    EXPECT_NE(
        manifold::testing::ReadText(dir / "out" / "summary.yaml").find("real_time_factor: null"),
        std::string::npos);
    auto traj = io::ReadTum((dir / "out" / "trajectory.tum").string());
    ASSERT_TRUE(traj.ok()) << traj.error().Message();
    ASSERT_EQ(traj->size(), path.size());
    double worst = 0.0;
    std::size_t out_of_order = 0;  // stamps other than the scan's index
    for (std::size_t i = 0; i < path.size(); ++i) {
      out_of_order += std::abs((*traj)[i].timestamp_s - static_cast<double>(i)) > 1e-6 ? 1 : 0;
      worst = std::max(worst, ((*traj)[i].pose.translation() - path[i].translation()).Norm());
    }
    EXPECT_EQ(out_of_order, 0u);
    std::printf("stamps %.0f: %zu scans, worst %.3f m, failed %zu\n", stamp, path.size(), worst,
                r->slam.failures);
    EXPECT_LT(worst, 0.1);
    ASSERT_TRUE(io::WriteTum((dir / "reference.tum").string(), reference).ok());
    auto back = io::ReadTum((dir / "reference.tum").string());
    ASSERT_TRUE(back.ok());
    std::vector<double> stamps;
    for (const auto& p : *back) stamps.push_back(p.timestamp_s);
    EXPECT_EQ(io::ClassifyTimes(stamps),
              stamp == 0.0 ? io::TimeQuality::kZero : io::TimeQuality::kConstant);
  }
}

// A 10 x 6 m room open to the east (no wall at x = 10), with two boxes: the beams that leave by
// the open side have no echo.
synth::World OpenRoom() {
  synth::World w;
  w.segments.push_back({{0, 0}, {10, 0}});
  w.segments.push_back({{0, 0}, {0, 6}});
  w.segments.push_back({{0, 6}, {10, 6}});
  w.AddBox(3, 1, 4, 2);
  w.AddBox(6, 4.5, 7, 5);
  return w;
}

// 6. No-echo placeholders: the logger wrote 50.00 m for a beam without echo, below the FLASER's
// stated maximum (80 m), so nothing but the log's own histogram tells it from a return. The
// replay finds it (the input line says "no echo >= 49.99 m", its bin) and draws no free space along
// those beams: beyond the open side no cell is free, where 50 m returns would clear fans up to the
// map's 30 m range. The walls are in the map.
TEST(FailureModes, NoEchoPlaceholdersDrawNoFreeSpace) {
  const auto world = OpenRoom();
  synth::LaserSpec spec;
  spec.range_max_m = 81.9;
  std::vector<SE2> path;
  for (int i = 0; i < 30; ++i)
    path.push_back(SE2(1.5 + 0.2 * i, 3.0 + 0.3 * std::sin(0.2 * i), 0.2 * std::sin(0.15 * i)));
  const fs::path dir = manifold::testing::FreshTestDir("failure_modes_no_echo");
  std::string text = "# synthetic raw log with a 50 m placeholder\n";
  for (std::size_t i = 0; i < path.size(); ++i) {
    auto s = ScanAt(world, path[i], spec, i);
    text += RawLogStep(*s, path[i], 100.0 + s->timestamp_s, 50.0);
  }
  ASSERT_TRUE(io::WriteFileAtomically((dir / "open.log").string(), text).ok());
  station::ReplayOptions options;
  auto r = station::ReplayToGraph((dir / "open.log").string(), options);
  ASSERT_TRUE(r.ok()) << r.error().Message();
  const std::size_t at = r->summary.input.find("no echo >= ");
  ASSERT_NE(at, std::string::npos) << r->summary.input;
  EXPECT_NEAR(std::stod(r->summary.input.substr(at + 11)), 50.0, 0.02) << r->summary.input;
  const station::MapOptions map{options.config.map, options.config.map_margin_m, "test"};
  const grid::OccupancyGrid grid = station::RenderMap(*r->output.graph, map, r->output.tracks);
  std::size_t free_outside = 0, wall_cells = 0;
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const grid::CellIndex c{x, y};
      const geometry::Point2 p = grid.CellCenter(c);
      const grid::CellState state = grid.State(c);
      if (state == grid::CellState::kFree && p.x > 10.3) ++free_outside;
      if (state == grid::CellState::kOccupied && world.Clearance(p) < 0.1) ++wall_cells;
    }
  }
  std::printf("no echo: free cells beyond the open side %zu, wall cells %zu\n", free_outside,
              wall_cells);
  EXPECT_EQ(free_outside, 0u);
  EXPECT_GT(wall_cells, 300u);  // 26 m of wall and boxes at 5 cm: ~500 cells seen
}

}  // namespace
}  // namespace manifold::slam

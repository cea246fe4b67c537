// The teammate positions each live scan was masked with, recorded in the session log: the
// comment reads back to the very same doubles, a log says whether it recorded them, and a
// replay masked with them tracks exactly as the live robot did, without its teammates' tracks.
#include "station/team_mask_log.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "station/robot_tracks.h"
#include "support/files.h"
#include "teammate_scene.h"

namespace manifold::station {
namespace {

using geometry::Point2;
using geometry::SE2;
namespace synth = manifold::testing;

TEST(TeamMaskLog, ACommentReadsBackToTheSameDoubles) {
  const std::vector<Point2> others{{0.1, -3.141592653589793}, {1e-7, 12345.678901234567}};
  const std::string text = FormatTeamMask("Robot2", 123.45678901234, others);
  EXPECT_EQ(text.rfind("team Robot2 123.45678901234 2 0.1 -3.141592653589793 ", 0), 0u) << text;
  const auto r = ParseTeamMask(text);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->robot, "Robot2");
  EXPECT_EQ(r->time_s, 123.45678901234);
  ASSERT_EQ(r->others.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(r->others[i].x, others[i].x);
    EXPECT_EQ(r->others[i].y, others[i].y);
  }
  const auto none = ParseTeamMask(FormatTeamMask("R", 1.0, {}));
  ASSERT_TRUE(none.has_value());
  EXPECT_TRUE(none->others.empty());
}

TEST(TeamMaskLog, OtherOrCorruptCommentsAreNotMasks) {
  for (const char* text : {"start_utc 2026-12-13T09:00:00Z", "team", "team R", "team R 1.0",
                           "team R 1.0 1 2.0", "team R 1.0 1 2.0 3.0 4.0", "team R x 0",
                           "team R 1.0 -1", "team R 1.0 1.5 2 3", "teams R 1.0 0"}) {
    EXPECT_FALSE(ParseTeamMask(text).has_value()) << text;
  }
}

TEST(TeamMaskLog, ALogSaysWhetherItRecordedItsMasks) {
  const auto dir = manifold::testing::FreshTestDir("team_mask_log");
  const std::string recorded =
      manifold::testing::WriteText(dir / "recorded.log",
                                   "# manifold-session 1\n# robots A,B\n# team_masks recorded\n"
                                   "0.100000 A < SEN {Time 1.0} {Type RangeScanner}\n"
                                   "# " +
                                       FormatTeamMask("A", 1.0, {{2.0, 3.0}}) +
                                       "\n"
                                       "# " +
                                       FormatTeamMask("A", 1.0, {{4.0, 5.0}}) +
                                       "\n"
                                       "# " +
                                       FormatTeamMask("B", 1.5, {{6.0, 7.0}}) +
                                       "\n"
                                       "# a comment\n")
          .string();
  RecordedTeamMasks masks = RecordedTeamMasks::Read(recorded);
  EXPECT_TRUE(masks.recorded());
  EXPECT_EQ(masks.size(), 3u);
  // Two scans with the same stamp take the records in the log's order.
  EXPECT_EQ(masks.Take("A", 1.0).at(0).x, 2.0);
  EXPECT_EQ(masks.Take("A", 1.0).at(0).x, 4.0);
  EXPECT_TRUE(masks.Take("A", 1.0).empty());
  EXPECT_TRUE(masks.Take("B", 1.2).empty());
  EXPECT_EQ(masks.Take("B", 1.5).at(0).y, 7.0);

  const std::string older =
      manifold::testing::WriteText(dir / "older.log",
                                   "# manifold-session 1\n# robots A\n0.1 A < SEN {Time 1.0}\n")
          .string();
  EXPECT_FALSE(RecordedTeamMasks::Read(older).recorded());
  const std::string carmen =
      manifold::testing::WriteText(dir / "x.log", "# team_masks recorded\nODOM 0 0 0\n").string();
  EXPECT_FALSE(RecordedTeamMasks::Read(carmen).recorded());
  EXPECT_FALSE(RecordedTeamMasks::Read((dir / "absent.log").string()).recorded());
}

// RobotTracks' own test case (a teammate driving off along a corridor, in the still robot's
// view): live, A is masked from the team board that B's track fills, and the masks are
// recorded; A alone, masked with the recordings, gives the very same poses. Alone without them
// it is dragged along by B's body.
TEST(TeamMaskLog, ARobotMaskedWithTheRecordingTracksExactlyAsLive) {
  const SE2 a_pose(0.0, -0.5, 0.0);
  auto b_pose = [](double t) { return SE2(1.0 + 0.5 * t, -0.5, 0.0); };
  auto scan_of = [&](const SE2& pose, const SE2& other, const SE2& start, double t,
                     std::uint64_t seed) {
    return ScanInput{"", synth::ScanBesideTeammate(pose, other, t, seed), pose, start, false};
  };
  slam::SlamOptions o;
  o.motion_prior = slam::MotionPrior::kOdometry;
  o.degenerate_keeps_prediction = true;
  RecordedTeamMasks recording;
  recording.set_recorded(true);
  std::vector<SE2> live;
  {
    graph::Graph graph;
    TeamBoard team;
    RobotTracks a(RobotId{0}, "A", &graph, o, &team);
    RobotTracks b(RobotId{1}, "B", &graph, o, &team);
    a.RecordMasksWith([&](double t, const std::vector<Point2>& others) {
      recording.Add({"A", t, others});
    });
    for (int i = 0; i <= 40; ++i) {
      const double t = 0.2 * i;
      b.OnInput(scan_of(b_pose(t), a_pose, b_pose(0.0), t, 2 * i));
      a.OnInput(scan_of(a_pose, b_pose(t), a_pose, t, 2 * i + 1));
      live.push_back(a.world_T_robot());
    }
  }
  EXPECT_GT(recording.size(), 30u);  // B was reported near A's time for (nearly) every scan
  auto alone = [&](RecordedTeamMasks* masks) {
    graph::Graph graph;
    TeamBoard empty;  // no teammate reports: only the recording can mask B
    RobotTracks a(RobotId{0}, "A", &graph, o, &empty);
    if (masks != nullptr) a.UseRecordedMasks(masks);
    std::vector<SE2> poses;
    for (int i = 0; i <= 40; ++i) {
      const double t = 0.2 * i;
      a.OnInput(scan_of(a_pose, b_pose(t), a_pose, t, 2 * i + 1));
      poses.push_back(a.world_T_robot());
    }
    return poses;
  };
  const std::vector<SE2> replayed = alone(&recording);
  ASSERT_EQ(replayed.size(), live.size());
  double worst_live = 0.0;
  for (std::size_t i = 0; i < live.size(); ++i) {
    EXPECT_EQ(replayed[i].x(), live[i].x()) << i;
    EXPECT_EQ(replayed[i].y(), live[i].y()) << i;
    EXPECT_EQ(replayed[i].theta(), live[i].theta()) << i;
    worst_live = std::max(worst_live, (live[i].translation() - a_pose.translation()).Norm());
  }
  EXPECT_LT(worst_live, 0.02);
  double worst_unmasked = 0.0;
  for (const SE2& p : alone(nullptr)) {
    worst_unmasked = std::max(worst_unmasked, (p.translation() - a_pose.translation()).Norm());
  }
  EXPECT_GT(worst_unmasked, 0.1);  // what the recording spares the replay
}

}  // namespace
}  // namespace manifold::station

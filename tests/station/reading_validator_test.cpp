// The station's edge check of a robot's readings (issue 13): beam counts as the server prints
// FOV and Resolution, ranges within the scanner's MaxRange, mounts near the robot, odometry
// steps a robot can drive, monotonic time; streams that keep to a new frame are followed.
#include "station/reading_validator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "station/stream_decoder.h"
#include "usarsim/numbers.h"

namespace manifold::station {
namespace {

usarsim::RangeScannerReading Laser(double time_s, double fov, double res, std::size_t n,
                                   double range_m = 2.0) {
  usarsim::RangeScannerReading r;
  r.time_s = time_s;
  r.name = "Scanner1";
  r.fov_rad = fov;
  r.resolution_rad = res;
  r.ranges_m.assign(n, range_m);
  return r;
}

usarsim::OdometryReading Odometry(std::optional<double> time_s, double x, double y = 0.0,
                                  double theta = 0.0) {
  return {time_s, "Odometry", x, y, theta};
}

// A value as the server prints it: truncated to 4 decimals (usarsim::FormatRealTruncated).
double Printed(double v) { return std::trunc(v * 1e4) / 1e4; }

TEST(BeamCountRange, HoldsTheTrueCountOfEveryLaserPrintedWithFourDecimals) {
  // Resolutions from 0.1 to 2 degrees over 90..360 degree fans: the count of the true values
  // (UDK: floor(FOV/Res)+1) lies within what the printed values allow, and from 0.25 degrees
  // on the allowed range stays narrow enough to refuse a count 10 % off (or 6 beams).
  for (double fov_deg : {90.0, 180.0, 240.0, 270.0, 360.0}) {
    for (double res_deg = 0.1; res_deg <= 2.0; res_deg += 0.05) {
      const double fov = fov_deg * std::numbers::pi / 180.0;
      const double res = res_deg * std::numbers::pi / 180.0;
      const auto n = static_cast<long long>(std::floor(fov / res + 1e-9)) + 1;
      const auto [lo, hi] = BeamCountRange(Printed(fov), Printed(res), 0);
      EXPECT_LE(lo, n) << fov_deg << " deg / " << res_deg << " deg";
      EXPECT_GE(hi, n) << fov_deg << " deg / " << res_deg << " deg";
      if (res_deg >= 0.25) {
        EXPECT_LE(hi - lo, std::max(6LL, n / 10)) << fov_deg << " deg / " << res_deg << " deg";
      }
    }
  }
  // The 0.25 degree laser: Resolution 0.0043 and FOV 3.1415 on the wire, 721 beams.
  const auto [lo, hi] = BeamCountRange(3.1415, 0.0043, 2);
  EXPECT_LE(lo, 721);
  EXPECT_GE(hi, 721);
  // A value printed with more digits is trusted to more digits.
  const auto [lo6, hi6] = BeamCountRange(3.141593, 0.004363, 0);
  EXPECT_GE(lo6, 719);
  EXPECT_LE(hi6, 722);
}

TEST(ReadingValidator, AQuarterDegreeLaserPassesAndAWrongCountOrAnUnphysicalRangeDoesNot) {
  ReadingValidator v;
  EXPECT_TRUE(v.Admit(Laser(1.0, 3.1415, 0.0043, 721)).ok());
  EXPECT_TRUE(v.Admit(Laser(1.2, 3.1415, 0.0174, 181)).ok());
  EXPECT_FALSE(v.Admit(Laser(1.4, 3.1415, 0.0174, 171)).ok());  // 10 beams short
  auto nan = Laser(1.6, 3.1415, 0.0174, 181);
  nan.ranges_m[7] = std::numeric_limits<double>::quiet_NaN();
  const Status refused = v.Admit(nan);
  ASSERT_FALSE(refused.ok());
  EXPECT_TRUE(IsRejection(refused.error()));
  EXPECT_NE(refused.error().what.find("range 7"), std::string::npos) << refused.error().what;
  EXPECT_FALSE(v.Admit(Laser(1.8, 3.1415, 0.0174, 181, 5000.0)).ok());  // beyond 1000 m
  EXPECT_TRUE(v.Admit(Laser(2.0, 3.1415, 0.0174, 181, -1.0)).ok());     // UT2004's no echo
  // After the CONF, ranges are held to its MaxRange (+5 %).
  usarsim::RangeScannerConf conf;
  conf.items.push_back({"Scanner1", 20.0, 0.1, 0.0174, 3.1415, std::nullopt, std::nullopt});
  EXPECT_TRUE(v.Admit(conf).ok());
  EXPECT_TRUE(v.Admit(Laser(2.2, 3.1415, 0.0174, 181, 20.0)).ok());
  EXPECT_FALSE(v.Admit(Laser(2.4, 3.1415, 0.0174, 181, 25.0)).ok());
  // A 2 pi fan of 31k beams is more than max_beams.
  EXPECT_FALSE(v.Admit(Laser(2.6, 6.2831, 0.0002, 31416)).ok());
  EXPECT_EQ(v.stats().rejected, 5u);
  EXPECT_NE(v.stats().last_problem.find("more than 8192"), std::string::npos)
      << v.stats().last_problem;
}

TEST(ReadingValidator, ConfAndGeoOutsidePhysicalSenseAreRefused) {
  ReadingValidator v;
  usarsim::RangeScannerConf conf;
  conf.items.push_back({"Scanner1", 1e9, 0.1, 0.0174, 3.1415, std::nullopt, std::nullopt});
  EXPECT_FALSE(v.Admit(conf).ok());
  conf.items.front().max_range_m = 0.05;  // below MinRange
  EXPECT_FALSE(v.Admit(conf).ok());
  usarsim::SensorGeo geo{"RangeScanner", {{"Scanner1", {{5000.0, 0.0, 0.0}, {}}, "", {}}}};
  const Status far = v.Admit(geo);
  ASSERT_FALSE(far.ok());
  EXPECT_NE(far.error().what.find("5000.00 m from the robot"), std::string::npos)
      << far.error().what;
  geo.items.front().pose.location = {0.144, 0.0, -0.09};
  EXPECT_TRUE(v.Admit(geo).ok());
}

TEST(ReadingValidator, OdometryStepsARobotCannotDriveAreRefusedAndAPersistentJumpIsFollowed) {
  ReadingValidator v;
  EXPECT_TRUE(v.Admit(Odometry(1.0, 0.0)).ok());
  EXPECT_TRUE(v.Admit(Odometry(1.2, 0.14)).ok());  // 0.7 m/s
  // A reading a million metres off, or a kilometre away 0.2 s later, is refused; the next
  // ordinary one is fine.
  EXPECT_FALSE(v.Admit(Odometry(1.3, 1e6)).ok());
  const Status jump = v.Admit(Odometry(1.4, 1000.0));
  ASSERT_FALSE(jump.ok());
  EXPECT_NE(jump.error().what.find("is more than a robot drives"), std::string::npos)
      << jump.error().what;
  EXPECT_TRUE(v.Admit(Odometry(1.6, 0.42)).ok());
  // The frame jumps by 100 m and stays there: refused until reanchor_after readings agree, then
  // followed, with the later readings moved back next to the last one before the jump.
  const int k = v.limits().reanchor_after;
  double t = 1.8, x = 100.42;
  for (int i = 1; i < k; ++i, t += 0.2, x += 0.1) EXPECT_FALSE(v.Admit(Odometry(t, x)).ok());
  EXPECT_TRUE(v.Admit(Odometry(t, x)).ok());
  EXPECT_EQ(v.stats().reanchors, 1u);
  const geometry::SE2 moved = v.CorrectOdometry(usarsim::WireToWorldSE2(x, 0.0, 0.0));
  // k - 1 readings of 0.1 m each after the first of the new frame.
  EXPECT_NEAR(moved.x(), 0.42 + 0.1 * (k - 1), 1e-9);
  EXPECT_TRUE(v.Admit(Odometry(t + 0.2, x + 0.1)).ok());
  // A new spawn starts the odometry again from its origin.
  usarsim::Init init;
  EXPECT_TRUE(v.Admit(init).ok());
  EXPECT_TRUE(v.Admit(Odometry(t + 0.4, 0.0)).ok());
  EXPECT_NEAR(v.CorrectOdometry(geometry::SE2(1.0, 0.0, 0.0)).x(), 1.0, 1e-12);
}

TEST(ReadingValidator, TimeThatGoesBackOrJumpsIsRefusedUntilTheNewClockHolds) {
  ReadingValidator v;
  EXPECT_TRUE(v.Admit(Laser(10.0, 3.1415, 0.0174, 181)).ok());
  EXPECT_TRUE(v.Admit(Laser(10.2, 3.1415, 0.0174, 181)).ok());
  // A single reading from the past, or 1e7 s ahead, is refused; the clock goes on.
  EXPECT_FALSE(v.Admit(Laser(3.0, 3.1415, 0.0174, 181)).ok());
  EXPECT_FALSE(v.Admit(Laser(1e7, 3.1415, 0.0174, 181)).ok());
  EXPECT_TRUE(v.Admit(Laser(10.4, 3.1415, 0.0174, 181)).ok());
  EXPECT_EQ(v.stats().time_backwards, 1u);
  EXPECT_EQ(v.stats().time_jumps, 1u);
  // The clock restarts at 0 and keeps going: followed after reanchor_after readings.
  const int k = v.limits().reanchor_after;
  for (int i = 0; i < k - 1; ++i) EXPECT_FALSE(v.Admit(Laser(0.2 * i, 3.1415, 0.0174, 181)).ok());
  EXPECT_TRUE(v.Admit(Laser(0.2 * (k - 1), 3.1415, 0.0174, 181)).ok());
  EXPECT_EQ(v.stats().reanchors, 1u);
  EXPECT_NE(v.stats().last_problem.find("went back"), std::string::npos);
  EXPECT_TRUE(v.Admit(Laser(0.2 * k, 3.1415, 0.0174, 181)).ok());
  // Readings of different kinds may share a Time (laser, then the odometry of that Time).
  EXPECT_TRUE(v.Admit(Odometry(0.2 * k, 0.0)).ok());
}

TEST(ReadingValidator, SightingsFarFromTheRobotAndCommandsFromAServerAreTold) {
  ReadingValidator v;
  usarsim::RfidReading rfid;
  rfid.tags.push_back({7, {1.0, 0.5, 0.0}, std::nullopt});
  EXPECT_TRUE(v.Admit(rfid).ok());
  rfid.tags.push_back({8, {1e6, 0.0, 0.0}, std::nullopt});
  EXPECT_FALSE(v.Admit(rfid).ok());
  EXPECT_TRUE(IsClientCommand(usarsim::Init{}));
  EXPECT_TRUE(IsClientCommand(usarsim::GetConf{"RangeScanner", std::nullopt}));
  EXPECT_FALSE(IsClientCommand(Odometry(1.0, 0.0)));
}

TEST(StreamDecoder, ARefusedReadingYieldsNothingAndIsCountedApartFromMalformedLines) {
  StreamDecoder d;
  std::vector<StreamInput> out;
  ASSERT_TRUE(d.Feed("A", "SEN {Time 1.0} {Type Odometry} {Name Odometry} {Pose 0,0,0}", &out));
  const Status far =
      d.Feed("A", "SEN {Time 1.2} {Type Odometry} {Name Odometry} {Pose 1000000,0,0}", &out);
  ASSERT_FALSE(far.ok());
  EXPECT_TRUE(IsRejection(far.error()));
  const Status malformed = d.Feed("A", "SEN {Time 1.4} {Type RangeScanner} {Range", &out);
  ASSERT_FALSE(malformed.ok());
  EXPECT_FALSE(IsRejection(malformed.error()));
  // The 0.25 degree laser decodes (its beam count is the validator's to check).
  ASSERT_TRUE(d.Feed(
      "A",
      "SEN {Time 1.4} {Type RangeScanner} {Name S} {Resolution 0.0043} {FOV 3.1415} "
      "{Range " +
          [] {
            std::string r;
            for (int i = 0; i < 721; ++i) r += (i ? ",1.0" : "1.0");
            return r;
          }() +
          "}",
      &out));
  d.Flush(&out);
  ASSERT_EQ(out.size(), 1u);
  const auto& scan = std::get<ScanInput>(out[0]);
  EXPECT_EQ(scan.scan->ranges_m.size(), 721u);
  EXPECT_NEAR(scan.odom_T_robot->x(), 0.0, 1e-12);  // the refused odometry never arrived
  ASSERT_NE(d.validation("A"), nullptr);
  EXPECT_EQ(d.validation("A")->rejected, 1u);
}

}  // namespace
}  // namespace manifold::station

// The recorded sessions in tests/usarsim/data (README there): every protocol line of both
// dialects decodes, the dialect is told from the first STA, and the laser lines convert with
// the beam count their FOV/Resolution give.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "usarsim/dialect.h"
#include "usarsim/laser.h"

namespace manifold::usarsim {
namespace {

struct Record {
  char direction = '<';  // '<' from the server, '>' to it
  std::string line;
};

// The records of a session log (`<time> <robot> <dir> <raw line>`; '#' lines skipped).
std::vector<Record> Records(const std::string& name) {
  std::ifstream in(std::string(MANIFOLD_SOURCE_DIR) + "/tests/usarsim/data/" + name);
  EXPECT_TRUE(in.good()) << name;
  std::vector<Record> out;
  for (std::string text; std::getline(in, text);) {
    if (text.empty() || text[0] == '#') continue;
    const std::size_t robot = text.find(' ');
    const std::size_t dir = text.find(' ', robot + 1);
    if (robot == std::string::npos || dir == std::string::npos || dir + 3 > text.size()) {
      ADD_FAILURE() << "bad record: " << text;
      continue;
    }
    out.push_back({text[dir + 1], text.substr(dir + 3)});
  }
  return out;
}

struct Tally {
  int lines = 0, refused = 0, scans = 0, tags = 0, victim_parts = 0;
  std::optional<Dialect> dialect;
  int conflicts = 0;
};

Tally Replay(const std::string& name) {
  Tally t;
  DialectDetector detector;
  LaserScanOptions laser;
  for (const Record& r : Records(name)) {
    ++t.lines;
    auto m = Decode(r.line);
    if (!m) {
      ++t.refused;
      continue;
    }
    if (r.direction == '<') detector.Observe(*m);
    if (const auto* conf = std::get_if<RangeScannerConf>(&*m); conf && !conf->items.empty()) {
      laser = LaserOptionsFrom(conf->items[0]);
    } else if (const auto* s = std::get_if<RangeScannerReading>(&*m)) {
      auto scan = ToLaserScan(*s, laser);
      EXPECT_TRUE(scan.ok()) << (scan.ok() ? "" : scan.error().Message());
      EXPECT_EQ(BeamCount(s->fov_rad, s->resolution_rad), static_cast<int>(s->ranges_m.size()));
      t.scans += scan.ok();
    } else if (const auto* rfid = std::get_if<RfidReading>(&*m)) {
      t.tags += static_cast<int>(rfid->tags.size());
    } else if (const auto* parts = std::get_if<VictSensorReading>(&*m)) {
      t.victim_parts += static_cast<int>(parts->parts.size());
    }
  }
  t.dialect = detector.dialect();
  t.conflicts = detector.conflicts();
  return t;
}

TEST(SessionFixtures, UdkSessionFromOurSimulatorDecodes) {
  const Tally t = Replay("session-udk.log");
  EXPECT_GT(t.lines, 300);
  EXPECT_EQ(t.refused, 0);
  EXPECT_EQ(t.dialect, Dialect::kUdk);
  EXPECT_EQ(t.conflicts, 0);
  EXPECT_GE(t.scans, 25);
  EXPECT_GT(t.tags, 0);
}

TEST(SessionFixtures, Ut2004SessionFromOurSimulatorDecodes) {
  const Tally t = Replay("session-ut2004.log");
  EXPECT_GT(t.lines, 300);
  EXPECT_EQ(t.refused, 0);
  EXPECT_EQ(t.dialect, Dialect::kUt2004);
  EXPECT_EQ(t.conflicts, 0);
  EXPECT_GE(t.scans, 25);
  EXPECT_GT(t.tags, 0);
}

// Hand-written UT2004 lines in the shapes PROTOCOL.md Part 2 quotes (flippers in STA, grouped
// Sonar/Encoder/Touch and GEO, RFID with Mem, RFIDTag with spaces after commas, VictSensor
// parts and a NoVictims line without Name, RES with a lower-case status, -1 sonar ranges).
// Only MISSTA, a command manifold does not decode, is refused.
TEST(SessionFixtures, HandWrittenUt2004SessionDecodes) {
  const Tally t = Replay("session-ut2004-handwritten.log");
  EXPECT_EQ(t.refused, 1);
  EXPECT_EQ(t.dialect, Dialect::kUt2004);
  EXPECT_EQ(t.scans, 12);
  EXPECT_EQ(t.tags, 18);  // six readings of RFID (2 tags) and RFIDTag (1 tag)
  EXPECT_EQ(t.victim_parts, 4);
}

}  // namespace
}  // namespace manifold::usarsim

// Hostile input: every line here must be refused with an Error (never a crash, a throw or an
// out-of-bounds read; the fuzz target in tests/fuzz checks the same under sanitizers), and the
// codec must not depend on the process locale.
#include <gtest/gtest.h>

#include <clocale>
#include <cstdio>
#include <locale>
#include <random>
#include <string>
#include <vector>

#include "samples.h"
#include "usarsim/framer.h"
#include "usarsim/messages.h"

namespace manifold::usarsim {
namespace {

std::vector<std::string> MalformedCorpus() {
  std::vector<std::string> c = {
      "SEN {Type RangeScanner",  // unclosed
      "SEN {Type RangeScanner} {Name S} {Resolution 0.0174} {FOV 3.14} {Range 1,2",
      "SEN {Type {RangeScanner}}",                                       // nested
      "SEN { } {Type INS}",                                              // empty key
      "SEN {Type INS} {Name I} {Location 1,2,3} {Orientation 0,0,0} x",  // text outside
      "SEN {Type RangeScanner} {Name S} {Resolution 0.0174} {FOV 3.14} {Range 1.0,nan,2.0}",
      "SEN {Type RangeScanner} {Name S} {Resolution 0.0174} {FOV inf} {Range 1.0}",
      "SEN {Type RangeScanner} {Name S} {Resolution 0.0174} {FOV 3.14} {Range 1e308}",
      "SEN {Type RangeScanner} {Name S} {Resolution 0.0174} {FOV 3.14} {Range }",
      "SEN {Type RangeScanner} {Name S} {Resolution 0.0174} {FOV 3.14} {Range 1,,2}",
      "SEN {Type GroundTruth} {Name G} {Location 1,2} {Orientation 0,0,0}",
      "SEN {Type GroundTruth} {Name G} {Location 1,2,3,4} {Orientation 0,0,0}",
      "SEN {Type Odometry} {Name O} {Pose -inf,0,0}",
      "SEN {Type INS} {Name I} {Location 1e308,0,0} {Orientation 0,0,0}",
      "SEN {Type RFID} {Name R} {Location 1,2,3}",           // Location before ID
      "SEN {Type RFID} {Name R} {ID 1}",                     // tag without Location
      "SEN {Type RFID} {Name R} {ID int} {Location x,y,z}",  // template
      "SEN {Type VictSensor} {Name V} {Location 1,2,3}",
      "SEN {Type VictSensor} {Status NoVictims} {PartName Head} {Location 1,2,3}",
      "SEN {Type Encoder} {Name E Tick deg1}",
      "SEN {Type Encoder} {Name E}",
      "SEN {Type Sonar} {Range 1.0}",  // before any Name
      "SEN {Type Touch} {Name T Touch maybe}",
      "SEN {Name X}",  // no Type
      "DRIVE {Left NaN} {Right 1}",
      "DRIVE {Left 1} {Right inf}",
      "DRIVE {Left 1e308} {Right 1}",
      "DRIVE {Left 1}",
      "DRIVE {Left 1} {Right 1} {Normalized maybe}",
      "INIT {ClassName USARBot.P2AT} {Location 1,2}",
      "INIT {Name R} {Start Robot1}",
      "NFO {StartPoses -1}",
      "NFO {StartPoses 99999999999999999999999}",
      "NFO {Level X}",
      "STA {Type GroundVehicle} {Battery 12.5}",
      "STA {Time 1}",
      "CONF {Type GroundVehicle} {Name P2AT} {Mass heavy}",
      "GEO {Type RangeScanner} {Name S Location 0,0,0}",
      "GEO {Type RangeScanner} {Location 0,0,0} {Orientation 0,0,0}",
      "GETCONF {Name X}",
      "SET {Type RFIDReleaser} {Name Gun}",
      "RES {Type RFIDReleaser} {Name Gun}",
      "MISSTA {Time 1}",
      "{Name P3AT_0} {Class P3AT}",
      "",
      "\r\n",
      std::string("SEN {Type INS} {Name I\0x} {Location 0,0,0} {Orientation 0,0,0}", 60),
      "SEN {Type INS} {Name \x01\x02\xff\xfe} {Location 0,0,0} {Orientation 0,0,0}",
      std::string(1000, '{'),
      std::string(1000, '}'),
      "SEN " + std::string(70000, 'x'),
  };
  std::mt19937 rng(1234);
  for (int i = 0; i < 20; ++i) {  // binary garbage
    std::string s(64, '\0');
    for (char& ch : s) ch = static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng));
    s[0] = '\x01';
    c.push_back(s);
  }
  return c;
}

TEST(Malformed, CorpusIsRefusedWithWhatAndWhere) {
  for (const std::string& line : MalformedCorpus()) {
    auto m = Decode(line);
    EXPECT_FALSE(m.ok()) << Quote(line) << " decoded as " << MessageName(*m);
    if (!m.ok()) {
      EXPECT_FALSE(m.error().what.empty());
      EXPECT_FALSE(m.error().where.empty()) << Quote(line);
      EXPECT_LT(m.error().Message().size(), 300u) << "error text must stay bounded";
    }
  }
}

TEST(Malformed, MutatedSampleLinesNeverCrash) {
  if (!testing::HaveSamples()) GTEST_SKIP() << "no samples in " << MANIFOLD_USARSIM_SAMPLES_DIR;
  std::mt19937 rng(99);
  const std::string alphabet = "{} ,.-0123456789eEnaNi\t\r\n\0\xff";
  std::size_t decoded = 0, total = 0;
  for (const std::string& line : testing::SampleLines("udk-server-output-sample.txt")) {
    for (int k = 0; k < 40; ++k) {
      std::string s = line;
      const int edits = std::uniform_int_distribution<int>(1, 4)(rng);
      for (int e = 0; e < edits && !s.empty(); ++e) {
        const std::size_t pos = std::uniform_int_distribution<std::size_t>(0, s.size() - 1)(rng);
        s[pos] = alphabet[std::uniform_int_distribution<std::size_t>(0, alphabet.size() - 1)(rng)];
      }
      auto m = Decode(s);
      ++total;
      if (m.ok()) {
        ++decoded;
        EXPECT_TRUE(Decode(Encode(*m)).ok()) << Quote(s);  // whatever decodes re-encodes cleanly
      }
    }
  }
  EXPECT_GT(decoded, 0u);
  EXPECT_LT(decoded, total);
}

TEST(Malformed, OneMegabyteLineThroughTheFramer) {
  LineFramer f;
  std::vector<std::string> good;
  std::size_t too_long = 0;
  auto sink = [&](const FramedLine& l) {
    if (l.too_long) {
      ++too_long;
    } else {
      good.emplace_back(l.text);
    }
  };
  std::string mb = "SEN {Type RangeScanner} {Name S} {Resolution 0.0174} {FOV 3.14} {Range ";
  while (mb.size() < (1u << 20)) mb += "1.0000,";
  f.Feed(mb, sink);
  EXPECT_LE(f.buffer_capacity(), kMaxLineBytes);
  f.Feed("1.0}\r\nGETSTARTPOSES\r\n", sink);
  EXPECT_EQ(too_long, 1u);
  ASSERT_EQ(good.size(), 1u);
  EXPECT_TRUE(Decode(good[0]).ok());
}

// The codec uses from_chars/to_chars only, so a comma-decimal global locale changes nothing.
TEST(Locale, CommaDecimalLocaleDoesNotChangeTheWire) {
  const char* names[] = {"de_DE.UTF-8", "de_DE.utf8", "nl_NL.UTF-8", "fr_FR.UTF-8"};
  std::locale comma;
  bool found = false;
  for (const char* n : names) {
    try {
      comma = std::locale(n);
      found = true;
      break;
    } catch (const std::runtime_error&) {
    }
  }
  if (!found) {
    GTEST_SKIP()
        << "no comma-decimal locale installed (tried de_DE, nl_NL, fr_FR); "
           "make one with `localedef -i de_DE -f UTF-8 DIR/de_DE.UTF-8` and set LOCPATH=DIR";
  }
  const std::locale old = std::locale::global(comma);
  const std::string c_old = std::setlocale(LC_ALL, nullptr);
  std::setlocale(LC_ALL, comma.name().c_str());
  // Control: the locale really is comma-decimal for printf-style code.
  char control[16];
  std::snprintf(control, sizeof control, "%.1f", 1.5);
  EXPECT_STREQ(control, "1,5");
  const std::string line = Encode(GroundTruthReading{1.5, "GT", {{1.25, -2.5, 0}, {0, 0, 0.75}}});
  auto d = Decode("DRIVE {Left 0.5} {Right 1,25}");
  std::setlocale(LC_ALL, c_old.c_str());
  std::locale::global(old);
  EXPECT_EQ(line,
            "SEN {Time 1.5000} {Type GroundTruth} {Name GT} {Location 1.2500,-2.5000,0.0000} "
            "{Orientation 0.0000,0.0000,0.7500}\r\n");
  ASSERT_TRUE(d.ok());
  EXPECT_NEAR(std::get<Drive>(*d).left, 0.5, 1e-12);
  EXPECT_NEAR(std::get<Drive>(*d).right, 1.25, 1e-12);
}

}  // namespace
}  // namespace manifold::usarsim

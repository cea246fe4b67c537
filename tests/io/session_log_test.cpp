#include "io/session_log.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace manifold::io {
namespace {

namespace fs = std::filesystem;

std::string TempPath(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "manifold_session_test";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  fs::remove(p);
  return p.string();
}

std::string WriteText(const std::string& name, const std::string& text) {
  const std::string path = TempPath(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

struct Line {
  double t;
  const char* robot;
  Direction dir;
  std::string raw;
};

TEST(SessionLog, RoundTripKeepsTrickyProtocolLinesVerbatim) {
  const std::vector<Line> lines = {
      {0.0, "P2AT-1", Direction::kSent, "INIT {ClassName USARBot.P2AT} {Location 4.5,1.2,0.3}"},
      {0.25, "P2AT-1", Direction::kReceived, "SEN {Time 12.5} {Type RangeScanner} {Range 1.0,2.0}"},
      {0.5, "robot_2", Direction::kReceived, "{}"},
      {0.75, "robot_2", Direction::kReceived, ""},
      {1.000001, "robot_2", Direction::kSent, "  leading and trailing spaces  "},
      {2.5, "r\xc3\xa9mi", Direction::kReceived, "MSG {Text caf\xc3\xa9 \xe2\x9c\x93 \xff\xfe}"},
      {3.0, "P2AT-1", Direction::kReceived, "DRIVE {Left 1.0} {Right 1.0}\r\n"},  // CR LF stripped
      {1234567.123456, "P2AT-1", Direction::kSent, "# not a comment: it is a record"},
  };
  const std::string path = TempPath("session.log");
  {
    auto w = SessionLogWriter::Create(path, {{"world", "maps/dm-compWorldDay1/world.yaml"},
                                             {"start_utc", "2026-12-13T09:00:00Z"}});
    ASSERT_TRUE(w.ok()) << w.error().Message();
    for (const auto& l : lines) ASSERT_TRUE(w->Append(l.t, l.robot, l.dir, l.raw).ok());
    ASSERT_TRUE(w->Flush().ok());
    ASSERT_TRUE(w->Close().ok());
  }
  auto r = SessionLogReader::Open(path);
  ASSERT_TRUE(r.ok()) << r.error().Message();
  EXPECT_EQ(r->version(), 1);
  ASSERT_EQ(r->metadata().size(), 2u);
  EXPECT_EQ(r->metadata()[0].first, "world");
  EXPECT_EQ(r->metadata()[0].second, "maps/dm-compWorldDay1/world.yaml");
  EXPECT_EQ(r->metadata()[1].second, "2026-12-13T09:00:00Z");
  for (const auto& l : lines) {
    SCOPED_TRACE(l.raw);
    const auto rec = r->Next();
    ASSERT_TRUE(rec);
    EXPECT_NEAR(rec->time_s, l.t, 5e-7);
    EXPECT_EQ(rec->robot, l.robot);
    EXPECT_EQ(rec->direction, l.dir);
    std::string expected = l.raw;
    while (!expected.empty() && (expected.back() == '\n' || expected.back() == '\r'))
      expected.pop_back();
    EXPECT_EQ(rec->line, expected);
  }
  EXPECT_FALSE(r->Next());
  EXPECT_TRUE(r->warnings().empty());
}

TEST(SessionLog, WriterValidatesItsInputs) {
  auto w = SessionLogWriter::Create(TempPath("invalid.log"), {});
  ASSERT_TRUE(w.ok());
  EXPECT_FALSE(w->Append(0.0, "two words", Direction::kSent, "X").ok());
  EXPECT_FALSE(w->Append(0.0, "", Direction::kSent, "X").ok());
  EXPECT_FALSE(w->Append(0.0, "tab\there", Direction::kSent, "X").ok());
  EXPECT_FALSE(w->Append(0.0, "r", Direction::kSent, "a\nb").ok());
  EXPECT_FALSE(w->Append(0.0, "r", Direction::kSent, "a\rb").ok());
  EXPECT_FALSE(w->Append(NAN, "r", Direction::kSent, "X").ok());
  EXPECT_TRUE(w->Append(0.0, "r", Direction::kSent, "X").ok());
  EXPECT_FALSE(SessionLogWriter::Create(TempPath("meta.log"), {{"bad key", "v"}}).ok());
}

TEST(SessionLog, CommentsAfterTheFirstRecordAreSkippedByTheReader) {
  const std::string path = TempPath("comments.log");
  {
    auto w = SessionLogWriter::Create(path, {{"robots", "r1"}});
    ASSERT_TRUE(w.ok());
    ASSERT_TRUE(w->Append(0.5, "r1", Direction::kSent, "INIT {Name r1}").ok());
    ASSERT_TRUE(w->AppendComment("operator 0.750000 pause r1").ok());
    EXPECT_FALSE(w->AppendComment("two\nlines").ok());
    EXPECT_FALSE(w->AppendComment("a\rb").ok());
    ASSERT_TRUE(w->Append(1.0, "r1", Direction::kSent, "DRIVE {Left 0} {Right 0}").ok());
    ASSERT_TRUE(w->Close().ok());
    EXPECT_FALSE(w->AppendComment("after close").ok());
  }
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\n# operator 0.750000 pause r1\n"), std::string::npos) << text;
  auto r = SessionLogReader::Open(path);
  ASSERT_TRUE(r.ok());
  const auto first = r->Next(), second = r->Next();
  ASSERT_TRUE(first && second);
  EXPECT_EQ(first->line, "INIT {Name r1}");
  EXPECT_EQ(second->line, "DRIVE {Left 0} {Right 0}");
  EXPECT_FALSE(r->Next());
  EXPECT_TRUE(r->warnings().empty());
}

TEST(SessionLog, CreateRefusesToClobberAnExistingRecording) {
  const std::string path = TempPath("existing.log");
  { ASSERT_TRUE(SessionLogWriter::Create(path, {}).ok()); }
  auto again = SessionLogWriter::Create(path, {});
  ASSERT_FALSE(again.ok());
  EXPECT_NE(again.error().Message().find(path), std::string::npos);
  EXPECT_TRUE(SessionLogWriter::Create(path, {}, /*overwrite=*/true).ok());
}

TEST(SessionLog, FlushedRecordsAreReadableWhileTheWriterIsOpen) {
  const std::string path = TempPath("live.log");
  auto w = SessionLogWriter::Create(path, {});
  ASSERT_TRUE(w.ok());
  ASSERT_TRUE(w->Append(0.5, "r1", Direction::kReceived, "STA {Time 1}").ok());
  ASSERT_TRUE(w->Flush().ok());
  auto r = SessionLogReader::Open(path);
  ASSERT_TRUE(r.ok());
  const auto rec = r->Next();
  ASSERT_TRUE(rec);
  EXPECT_EQ(rec->line, "STA {Time 1}");
}

TEST(SessionLog, NewerVersionIsAClearError) {
  auto r = SessionLogReader::Open(WriteText("v2.log", "# manifold-session 2\n0.0 r < X\n"));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().what.find("version 2 is newer"), std::string::npos) << r.error().Message();
}

TEST(SessionLog, NotASessionLogIsAnError) {
  EXPECT_FALSE(SessionLogReader::Open(WriteText("other.log", "FLASER 3 1 2 3\n")).ok());
  EXPECT_FALSE(SessionLogReader::Open(WriteText("empty.log", "")).ok());
  EXPECT_FALSE(SessionLogReader::Open(WriteText("badver.log", "# manifold-session x\n")).ok());
  auto missing = SessionLogReader::Open(TempPath("missing.log"));
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().Message().find("missing.log"), std::string::npos);
}

TEST(SessionLog, CorruptLinesAreSkippedWithLineNumbers) {
  const std::string text =
      "# manifold-session 1\n"   // 1
      "# world w.yaml\n"         // 2
      "0.100000 r1 < GOOD 1\n"   // 3
      "abc r1 < X\n"             // 4 bad time
      "0.2 r1 ? X\n"             // 5 bad direction
      "0.3 r1\n"                 // 6 truncated
      "\n"                       // 7 blank: ignored
      "0.4 r1 >\n"               // 8 empty raw line, trailing space lost: still fine
      "0.5 r1 <X\n"              // 9 no separator
      "0.600000 r2 > GOOD 2\n";  // 10
  auto r = SessionLogReader::Open(WriteText("corrupt.log", text));
  ASSERT_TRUE(r.ok());
  std::vector<std::string> got;
  while (auto rec = r->Next()) got.push_back(rec->line);
  EXPECT_EQ(got, (std::vector<std::string>{"GOOD 1", "", "GOOD 2"}));
  std::vector<std::size_t> lines;
  for (const auto& w : r->warnings()) lines.push_back(w.line_no);
  EXPECT_EQ(lines, (std::vector<std::size_t>{4, 5, 6, 9}));
}

// What the writer refuses, the reader does not take either (found by tests/fuzz's
// session_log_fuzz: a record with CRs inside its raw line was read back as a protocol line).
TEST(SessionLog, TheReaderRefusesCarriageReturnsAndTimesTheWriterCannotWrite) {
  const std::string huge = "1" + std::string(300, '0');  // 1e300 s
  const std::string text =
      "# manifold-session 1\n"
      "0.1 r1 < SEN {T\r\rime 4.2}\n"  // 2: CR inside
      "0.2 r1 < END\r\r\n"             // 3: the reader drops one CR, one is left
      "0.3 r1 < GOOD\r\n"              // 4: CR LF ending: fine
      + huge +
      " r1 < X\n"                 // 5: 1e300 s
      "-1000000001 r1 < X\n"      // 6: beyond -kMaxSessionTimeS
      "999999999.5 r1 < LATE\n";  // 7: within
  auto r = SessionLogReader::Open(WriteText("cr.log", text));
  ASSERT_TRUE(r.ok());
  std::vector<std::string> got;
  while (auto rec = r->Next()) got.push_back(rec->line);
  EXPECT_EQ(got, (std::vector<std::string>{"GOOD", "LATE"}));
  std::vector<std::size_t> lines;
  for (const auto& w : r->warnings()) lines.push_back(w.line_no);
  EXPECT_EQ(lines, (std::vector<std::size_t>{2, 3, 5, 6}));
  // The writer's side: "%.6f" of 1e300 s would not fit its field (it was cut to 63 digits).
  EXPECT_FALSE(FormatSessionRecord(1e300, "r1", Direction::kSent, "X").ok());
  EXPECT_FALSE(FormatSessionRecord(-2e9, "r1", Direction::kSent, "X").ok());
  auto late = FormatSessionRecord(999999999.5, "r1", Direction::kSent, "X");
  ASSERT_TRUE(late.ok());
  EXPECT_EQ(*late, "999999999.500000 r1 > X");
}

// A record longer than a protocol line can be stops the reader with "line N too long"; a robot
// name longer than kMaxRobotNameBytes is refused by the writer.
TEST(SessionLog, ARecordLongerThanAProtocolLineIsTooLongAndLongNamesAreRefused) {
  const std::string text = "# manifold-session 1\n0.1 r1 < GOOD\n0.2 r1 < " +
                           std::string(kMaxRecordBytes, 'x') + "\n0.3 r1 < AFTER\n";
  auto r = SessionLogReader::Open(WriteText("long.log", text));
  ASSERT_TRUE(r.ok());
  ASSERT_TRUE(r->Next().has_value());
  EXPECT_FALSE(r->Next().has_value());
  ASSERT_TRUE(r->read_error().has_value());
  EXPECT_NE(r->read_error()->what.find("line 3 too long"), std::string::npos)
      << r->read_error()->what;
  EXPECT_TRUE(ValidateRobotName(std::string(kMaxRobotNameBytes, 'a')).ok());
  const Status long_name = ValidateRobotName(std::string(300, 'a'));
  ASSERT_FALSE(long_name.ok());
  EXPECT_NE(long_name.error().what.find("300 bytes long"), std::string::npos);
}

}  // namespace
}  // namespace manifold::io

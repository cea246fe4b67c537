#include "usarsim/segments.h"

#include <gtest/gtest.h>

namespace manifold::usarsim {
namespace {

TEST(ParseLine, CommandAndOrderedSegments) {
  auto p = ParseLine("SEN {Time 477.7582} {Type Encoder} {Name W1} {Tick 0}");
  ASSERT_TRUE(p.ok()) << p.error().Message();
  EXPECT_EQ(p->command, "SEN");
  ASSERT_EQ(p->segments.size(), 4u);
  EXPECT_EQ(p->segments[1].key, "Type");
  EXPECT_EQ(p->segments[1].value, "Encoder");
  EXPECT_EQ(p->segments[3].key, "Tick");
  EXPECT_EQ(p->segments[3].value, "0");
}

TEST(ParseLine, TouchingSegmentsSpacesAndLineEnds) {
  auto p = ParseLine("  GEO {Type INS}{Name a}  {Pose  0.0000,0.0000 }\t{Mount P3AT}\r\n");
  ASSERT_TRUE(p.ok()) << p.error().Message();
  ASSERT_EQ(p->segments.size(), 4u);
  EXPECT_EQ(p->segments[1].value, "a");
  EXPECT_EQ(p->segments[2].value, "0.0000,0.0000");
  EXPECT_EQ(p->segments[3].value, "P3AT");
}

TEST(ParseLine, RepeatedKeysKeptAndLookupIsCaseInsensitive) {
  auto p = ParseLine("sen {Type RFID} {ID 1} {Location 1,2,3} {id 2} {LOCATION 4,5,6}");
  ASSERT_TRUE(p.ok());
  EXPECT_TRUE(p->CommandIs("SEN"));
  ASSERT_NE(p->Find("id"), nullptr);
  EXPECT_EQ(p->Find("id")->value, "1");
  const std::size_t second = p->IndexOf("ID", p->IndexOf("ID") + 1);
  ASSERT_LT(second, p->segments.size());
  EXPECT_EQ(p->segments[second].value, "2");
  EXPECT_EQ(p->Find("location", second)->value, "4,5,6");
  EXPECT_EQ(p->Find("Missing"), nullptr);
}

TEST(ParseLine, CommandOnlyEmptyValueAndNoCommand) {
  auto bare = ParseLine("GETSTARTPOSES");
  ASSERT_TRUE(bare.ok());
  EXPECT_EQ(bare->command, "GETSTARTPOSES");
  EXPECT_TRUE(bare->segments.empty());
  auto truth = ParseLine("{Name P3AT_0} {End}");  // USARTruth replies carry no command
  ASSERT_TRUE(truth.ok());
  EXPECT_EQ(truth->command, "");
  EXPECT_EQ(truth->segments[1].key, "End");
  EXPECT_EQ(truth->segments[1].value, "");
}

TEST(ParseLine, RejectsMalformedWithColumn) {
  struct Case {
    const char* line;
    const char* what;
  };
  const Case cases[] = {
      {"SEN {Type INS", "unclosed"},
      {"SEN {Type {INS}}", "inside"},
      {"SEN {  }", "empty key"},
      {"SEN {}", "empty key"},
      {"SEN {Type INS} junk", "outside"},
      {"SEN junk {Type INS}", "outside"},
      {"SEN} {Type INS}", "stray"},
      {"SEN {Type INS}}", "outside"},
      {"", "empty line"},
      {"   \r\n", "empty line"},
  };
  for (const Case& c : cases) {
    auto p = ParseLine(c.line);
    ASSERT_FALSE(p.ok()) << c.line;
    EXPECT_NE(p.error().what.find(c.what), std::string::npos) << c.line << " -> " << p.error().what;
    EXPECT_NE(p.error().where.find("column"), std::string::npos);
  }
}

TEST(ParseLine, RejectsControlAndNonAsciiBytes) {
  const std::string nul = std::string("SEN {Type I") + '\0' + "NS}";
  EXPECT_FALSE(ParseLine(nul).ok());
  EXPECT_FALSE(ParseLine("SEN {Type I\x01NS}").ok());
  EXPECT_FALSE(ParseLine("SEN {Type \xc3\xa9}").ok());
  EXPECT_FALSE(ParseLine("SEN {Type A}\r{Name B}").ok());
}

TEST(ParseLine, StrayTextKeptOnlyWhenAllowed) {
  const char* line = "CONF {Type MisPkg} {Name Arm} {Link 1} ...";
  EXPECT_FALSE(ParseLine(line).ok());
  auto p = ParseLine(line, ParseOptions{.allow_stray_text = true});
  ASSERT_TRUE(p.ok());
  ASSERT_EQ(p->stray.size(), 1u);
  EXPECT_EQ(p->stray[0], "...");
  EXPECT_EQ(p->segments.size(), 3u);
}

TEST(SplitGrouped, OpensUt2004Groups) {
  auto g = SplitGrouped(
      {"Name", "Scanner1 Location 0.1439,0.0000,-0.0920 Orientation 0,0,0 Mount HARD"});
  ASSERT_TRUE(g.ok());
  ASSERT_EQ(g->size(), 4u);
  EXPECT_EQ((*g)[0].key, "Name");
  EXPECT_EQ((*g)[0].value, "Scanner1");
  EXPECT_EQ((*g)[1].value, "0.1439,0.0000,-0.0920");
  EXPECT_EQ((*g)[3].key, "Mount");
  auto spaced = SplitGrouped({"Name", "F1 Location 0.1, 0.2 ,0.3 Range 2"});
  ASSERT_TRUE(spaced.ok());
  ASSERT_EQ(spaced->size(), 3u);
  EXPECT_EQ((*spaced)[1].value, "0.1,0.2,0.3");
  EXPECT_FALSE(SplitGrouped({"Name", "F1 Range"}).ok());
  auto flat = SplitGrouped({"Name", "F1"});
  ASSERT_TRUE(flat.ok());
  EXPECT_EQ(flat->size(), 1u);
}

TEST(AppendSegment, SanitisesBracesAndLineBreaks) {
  std::string out = "INIT";
  AppendSegment(out, "Na me", "a}b{c\r\nd");
  EXPECT_EQ(out, "INIT {Na_me a_b_c__d}");
  auto p = ParseLine(out);
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p->segments.size(), 1u);
}

TEST(Quote, BoundedAndPrintable) {
  EXPECT_EQ(Quote(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(Quote(std::string(100, 'x')).size(), 43u);
}

}  // namespace
}  // namespace manifold::usarsim

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "web/json_reader.h"
#include "web/json_writer.h"

namespace manifold::web {
namespace {

TEST(JsonReader, ParsesEveryKindOfValue) {
  auto v = ParseJson(R"( {"a": [1, -2.5e1, true, false, null], "s": "x\"\\\/\n\u00e9\ud83d\ude00",
                         "o": {}, "e": []} )");
  ASSERT_TRUE(v.ok()) << v.error().Message();
  const JsonValue::Array& a = *v->Find("a")->array();
  ASSERT_EQ(a.size(), 5u);
  EXPECT_NEAR(*a[0].number(), 1.0, 1e-12);
  EXPECT_NEAR(*a[1].number(), -25.0, 1e-12);
  EXPECT_TRUE(*a[2].bool_value());
  EXPECT_FALSE(*a[3].bool_value());
  EXPECT_TRUE(a[4].is_null());
  EXPECT_EQ(*v->Find("s")->string(), "x\"\\/\n\xC3\xA9\xF0\x9F\x98\x80");
  EXPECT_TRUE(v->Find("o")->object()->empty());
  EXPECT_TRUE(v->Find("e")->array()->empty());
  EXPECT_EQ(v->Find("missing"), nullptr);
}

TEST(JsonReader, LastOfRepeatedKeysWins) {
  auto v = ParseJson(R"({"k": 1, "k": 2})");
  ASSERT_TRUE(v.ok());
  EXPECT_NEAR(*v->Find("k")->number(), 2.0, 1e-12);
}

TEST(JsonReader, RejectsMalformedTexts) {
  for (const char* bad :
       {"",      "{",       "[1,]",  "{\"a\":1,}", "01",        "1.",      ".5",
        "-",     "1e",      "tru",   "\"abc",      "\"a\x01\"", "\"\\x\"", "\"\\u12\"",
        "{a:1}", "[1] [2]", "1e999", "{\"a\" 1}",  "[1 2]",     "nul"}) {
    EXPECT_FALSE(ParseJson(bad).ok()) << "accepted: " << bad;
  }
}

TEST(JsonReader, ErrorsSayWhere) {
  auto v = ParseJson("[1, 2, x]");
  ASSERT_FALSE(v.ok());
  EXPECT_NE(v.error().where.find("byte 7"), std::string::npos) << v.error().Message();
}

TEST(JsonReader, LimitsNesting) {
  std::string deep(17, '[');
  deep += std::string(17, ']');
  EXPECT_FALSE(ParseJson(deep).ok());
  std::string ok(16, '[');
  ok += std::string(16, ']');
  EXPECT_TRUE(ParseJson(ok).ok());
  // Far deeper than the stack would allow without the limit.
  EXPECT_FALSE(ParseJson(std::string(100000, '[')).ok());
}

TEST(JsonReader, LoneSurrogateBecomesReplacementCharacter) {
  auto v = ParseJson(R"("\ud800x")");
  ASSERT_TRUE(v.ok());
  EXPECT_EQ(*v->string(), "\xEF\xBF\xBDx");
}

TEST(JsonWriter, StringsRoundTripThroughTheReader) {
  const std::string inputs[] = {"plain",         "quote \" backslash \\ slash /",
                                "tab\tnl\ncr\r", std::string("nul\0byte", 8),
                                "\x7F del",      "é ü 😀"};
  for (const std::string& s : inputs) {
    std::string out;
    AppendJsonString(&out, s);
    auto back = ParseJson(out);
    ASSERT_TRUE(back.ok()) << out;
    EXPECT_EQ(*back->string(), s);
  }
}

TEST(JsonWriter, InvalidUtf8BecomesReplacementCharacters) {
  // A lone continuation byte, a truncated sequence, an overlong '/', a surrogate, > U+10FFFF.
  std::string out;
  AppendJsonString(&out,
                   "a\x80"
                   "b\xE2\x82"
                   "c\xC0\xAF"
                   "d\xED\xA0\x80"
                   "e\xF4\x90\x80\x80");
  auto back = ParseJson(out);
  ASSERT_TRUE(back.ok()) << out;
  const std::string& s = *back->string();
  EXPECT_EQ(s.find('\x80' + std::string("b")), std::string::npos);
  EXPECT_NE(s.find("a\xEF\xBF\xBD"
                   "b"),
            std::string::npos);
  EXPECT_NE(s.find("e\xEF\xBF\xBD"), std::string::npos);
}

TEST(JsonWriter, NumbersKeepTheirDecimalsAndDropTrailingZeros) {
  const struct {
    double v;
    int decimals;
    const char* text;
  } cases[] = {
      {1.0, 2, "1"},    {1.5, 2, "1.5"},       {-1.25, 2, "-1.25"},        {0.004, 2, "0"},
      {-0.004, 2, "0"}, {0.005001, 2, "0.01"}, {123.456789, 3, "123.457"}, {1e20, 2, "1e+20"},
      {-7.0, 0, "-7"},  {0.05, 1, "0.1"},      {2.0 / 3.0, 6, "0.666667"}};
  for (const auto& c : cases) {
    std::string out;
    AppendJsonNumber(&out, c.v, c.decimals);
    EXPECT_EQ(out, c.text) << c.v;
  }
  std::string nan;
  AppendJsonNumber(&nan, std::nan(""), 2);
  EXPECT_EQ(nan, "null");
  std::string inf;
  AppendJsonNumber(&inf, INFINITY, 2);
  EXPECT_EQ(inf, "null");
}

TEST(JsonWriter, NumbersReadBackWithinHalfTheLastDecimal) {
  for (double v = -1000.0; v < 1000.0; v += 3.14159) {
    std::string out;
    AppendJsonNumber(&out, v, 2);
    auto back = ParseJson(out);
    ASSERT_TRUE(back.ok()) << out;
    EXPECT_NEAR(*back->number(), v, 0.005 + 1e-9);
  }
}

}  // namespace
}  // namespace manifold::web

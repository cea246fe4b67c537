#include "usarsim/numbers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace manifold::usarsim {
namespace {

TEST(ParseReal, AcceptsFixedForms) {
  struct Case {
    const char* text;
    double value;
  };
  const Case cases[] = {{"1", 1.0},  {"-0.000", 0.0}, {" 477.7582 ", 477.7582},
                        {".4", 0.4}, {"-.5", -0.5},   {"+2.25", 2.25},
                        {"3.", 3.0}, {"1,00", 1.0},   {"-2,5", -2.5}};
  for (const Case& c : cases) {
    auto v = ParseReal(c.text);
    ASSERT_TRUE(v.ok()) << c.text << ": " << v.error().what;
    EXPECT_NEAR(*v, c.value, 1e-12) << c.text;
  }
}

TEST(ParseReal, RejectsNonFiniteHugeExponentAndJunk) {
  for (const char* t : {"nan",        "NaN",
                        "inf",        "-inf",
                        "infinity",   "1e308",
                        "1e5",        "1E-3",
                        "0x10",       "",
                        " ",          "-",
                        ".",          "+",
                        "++1",        "1.2.3",
                        "1,2,3",      "1.5,2",
                        "abc",        "1 2",
                        "2000000000", "1000000000000000000000000000000000000000000"}) {
    EXPECT_FALSE(ParseReal(t).ok()) << "'" << t << "'";
  }
  EXPECT_FALSE(ParseReal("1,00", /*allow_decimal_comma=*/false).ok());
  auto e = ParseReal("abc");
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error().what, "value 'abc' is not a number");
}

TEST(ParseInt, Range) {
  EXPECT_EQ(*ParseInt("99999"), 99999);
  EXPECT_EQ(*ParseInt(" -5"), -5);
  EXPECT_EQ(*ParseInt("+7"), 7);
  EXPECT_FALSE(ParseInt("1.0").ok());
  EXPECT_FALSE(ParseInt("int").ok());
  EXPECT_FALSE(ParseInt("99999999999999999999").ok());
  EXPECT_FALSE(ParseInt("").ok());
}

TEST(ParseBool, AnyCase) {
  EXPECT_TRUE(*ParseBool("True"));
  EXPECT_TRUE(*ParseBool("true"));
  EXPECT_FALSE(*ParseBool("FALSE"));
  EXPECT_FALSE(ParseBool("bool").ok());
  EXPECT_FALSE(ParseBool("1").ok());
}

TEST(ParseRealList, SeparatorsAndErrors) {
  for (const char* t : {"1,2,3", "1 2 3", "1, 2, 3", "1 ,2 , 3", " 1\t2,3 "}) {
    auto v = ParseRealList(t);
    ASSERT_TRUE(v.ok()) << t;
    ASSERT_EQ(v->size(), 3u) << t;
    EXPECT_NEAR((*v)[2], 3.0, 1e-12);
  }
  for (const char* t : {"", "1,,2", ",1", "1,", "1, ", "1,nan", "1,...", "x,y,z"}) {
    EXPECT_FALSE(ParseRealList(t).ok()) << "'" << t << "'";
  }
  EXPECT_FALSE(ParseRealList("1,2,3", 2).ok());
}

TEST(ParseVec3, ExactlyThree) {
  auto v = ParseVec3("47.169998 -55.700001 -2.250000");
  ASSERT_TRUE(v.ok());
  EXPECT_NEAR(v->y, -55.700001, 1e-9);
  EXPECT_FALSE(ParseVec3("1,2").ok());
  EXPECT_FALSE(ParseVec3("1,2,3,4").ok());
}

TEST(FormatReal, FixedNoExponentNoNegativeZero) {
  EXPECT_EQ(FormatReal(477.75824, 4), "477.7582");
  EXPECT_EQ(FormatReal(-0.00001, 4), "0.0000");
  EXPECT_EQ(FormatReal(-1.5, 2), "-1.50");
  EXPECT_EQ(FormatReal(1e20, 1), "1000000000000000.0");
  EXPECT_EQ(FormatReal(1e-20, 4), "0.0000");
  EXPECT_EQ(FormatReal(3.0, 0), "3");
  EXPECT_EQ(FormatReal(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(FormatReal(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_FALSE(ParseReal(FormatReal(std::nan(""))).ok());
}

TEST(FormatRealTruncated, KeepsBeamCount) {
  const double pi = 3.14159265358979;
  EXPECT_EQ(FormatRealTruncated(pi, 4), "3.1415");
  EXPECT_EQ(FormatRealTruncated(pi / 180.0, 4), "0.0174");
  EXPECT_EQ(FormatRealTruncated(0.0174, 4), "0.0174");
  EXPECT_EQ(FormatRealTruncated(-0.29999999, 4), "-0.2999");
  const double fov = *ParseReal(FormatRealTruncated(pi, 4));
  const double res = *ParseReal(FormatRealTruncated(pi / 180.0, 4));
  EXPECT_EQ(static_cast<int>(std::floor(fov / res)) + 1, 181);
}

TEST(FormatVec3, RoundTrip) {
  const Vec3 v{1.23456, -0.5, 1e-7};
  EXPECT_EQ(FormatVec3(v, 4), "1.2346,-0.5000,0.0000");
  auto back = ParseVec3(FormatVec3(v, 4));
  ASSERT_TRUE(back.ok());
  EXPECT_NEAR(back->x, 1.2346, 1e-12);
}

}  // namespace
}  // namespace manifold::usarsim

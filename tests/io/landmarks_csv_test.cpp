#include "io/landmarks_csv.h"

#include <gtest/gtest.h>

namespace manifold::io {
namespace {

TEST(LandmarksCsv, ReadsTagsAndVictims) {
  const auto rows =
      ParseLandmarksCsv("type,id,x,y\nrfid,3,11.695,5.276\nvictim,2,-10.5,26.8\n", "t");
  ASSERT_TRUE(rows.ok()) << rows.error().Message();
  ASSERT_EQ(rows->size(), 2u);
  EXPECT_EQ((*rows)[0].type, "rfid");
  EXPECT_EQ((*rows)[0].id, 3);
  EXPECT_NEAR((*rows)[0].world_p.x, 11.695, 1e-12);
  EXPECT_EQ((*rows)[1].type, "victim");
  EXPECT_EQ((*rows)[1].id, 2);
  EXPECT_NEAR((*rows)[1].world_p.x, -10.5, 1e-12);
  EXPECT_NEAR((*rows)[1].world_p.y, 26.8, 1e-12);
}

TEST(LandmarksCsv, ReadsWhatItWrites) {
  const std::vector<LandmarkRow> rows = {{"victim", 4, {16.5, -8.25}}, {"rfid", 10001, {1.0, 2.0}}};
  const auto back = ParseLandmarksCsv(FormatLandmarksCsv(rows, 3), "t");
  ASSERT_TRUE(back.ok()) << back.error().Message();
  ASSERT_EQ(back->size(), 2u);
  EXPECT_EQ((*back)[1].id, 10001);
  EXPECT_NEAR((*back)[0].world_p.y, -8.25, 1e-12);
}

TEST(LandmarksCsv, NamesTheLineOfAnError) {
  const auto bad_type = ParseLandmarksCsv("type,id,x,y\nrfid,1,0,0\ntree,2,0,0\n", "f.csv");
  ASSERT_FALSE(bad_type.ok());
  EXPECT_EQ(bad_type.error().where, "f.csv:3");
  EXPECT_FALSE(ParseLandmarksCsv("type,id,x,y\nrfid,1,zero,0\n", "f").ok());
  EXPECT_FALSE(ParseLandmarksCsv("id,x,y\n", "f").ok());
  EXPECT_FALSE(ParseLandmarksCsv("", "f").ok());
  EXPECT_FALSE(ReadLandmarksCsv("/nonexistent/landmarks.csv").ok());
}

}  // namespace
}  // namespace manifold::io

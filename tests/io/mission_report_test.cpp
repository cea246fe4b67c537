#include "io/mission_report.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

namespace manifold::io {
namespace {

mapping::VictimEstimate Victim(std::int64_t id, double x, double y) {
  return {id, "Victim" + std::to_string(id), "alive", "VictRFID", {x, y}, {}};
}

TEST(VictimsTxt, IsTheLeaguesLayoutClosedByEnd) {
  auto a = Victim(3, 12.345, -0.004);
  auto b = Victim(11, 1.0, 2.5);
  b.method = "";
  EXPECT_EQ(FormatVictimsTxt({a, b}),
            "3, 12.35, -0.00, 0, VictRFID\n11, 1.00, 2.50, 0, unknown\nEND\n");
  EXPECT_EQ(FormatVictimsTxt({}), "END\n");
}

TEST(VictimsCsv, HasEveryColumnAndQuotesCommas) {
  auto v = Victim(4, 16.5, 8.25);
  v.name = "Victim, the fourth";
  v.sightings = {{30.0, "Robot2", {16.4, 8.25}}, {12.5, "Robot1", {16.6, 8.25}}};
  auto w = Victim(5, 1.0, 1.0);
  w.status = "";
  EXPECT_EQ(FormatVictimsCsv({v, w}),
            "id,name,status,x,y,sightings,spread_m,first_seen_s,robot\n"
            "4,\"Victim, the fourth\",alive,16.500,8.250,2,0.100,12.50,Robot1\n"
            "5,Victim5,unknown,1.000,1.000,0,0.000,,\n");
}

TEST(TagsCsv, SaysWhoDroppedEachTagAndWhere) {
  const mapping::TagEstimate found{7, {1.0, 2.0}, 3, "", std::nullopt, std::nullopt};
  const mapping::TagEstimate dropped{10001, {5.25, 6.5}, 2, "Robot3", geometry::Point2{5.2, 6.4},
                                     88.25};
  EXPECT_EQ(FormatTagsCsv({found, dropped}),
            "id,x,y,sightings,source,dropped_by,drop_x,drop_y,drop_time_s\n"
            "7,1.000,2.000,3,world,,,,\n"
            "10001,5.250,6.500,2,dropped,Robot3,5.200,6.400,88.25\n");
}

TEST(ReportYaml, ReadsBackWithEveryField) {
  ReportSummary s;
  s.info = {"manifold", "Office: west wing", "2024-01-01 12:00 UTC", 300.04};
  s.explored_m2 = 612.345;
  s.cleared_m2 = 400.0;
  s.victims_found = 5;
  s.rfid_tags = 21;
  s.distance_m = {{"Robot1", 45.014}, {"Robot2", 72.1}};
  s.files = {"map.tif", "victims.txt"};
  const YAML::Node y = YAML::Load(FormatReportYaml(s));
  EXPECT_EQ(y["team"].as<std::string>(), "manifold");
  EXPECT_EQ(y["mission"].as<std::string>(), "Office: west wing");
  EXPECT_EQ(y["date_time"].as<std::string>(), "2024-01-01 12:00 UTC");
  EXPECT_NEAR(y["mission_time_s"].as<double>(), 300.0, 1e-9);
  EXPECT_NEAR(y["explored_m2"].as<double>(), 612.35, 1e-9);
  EXPECT_NEAR(y["cleared_m2"].as<double>(), 400.0, 1e-9);
  EXPECT_EQ(y["victims_found"].as<int>(), 5);
  EXPECT_EQ(y["rfid_tags"].as<int>(), 21);
  ASSERT_EQ(y["robots"].size(), 2u);
  EXPECT_EQ(y["robots"][1]["name"].as<std::string>(), "Robot2");
  EXPECT_NEAR(y["robots"][0]["distance_m"].as<double>(), 45.01, 1e-9);
  ASSERT_EQ(y["files"].size(), 2u);
  EXPECT_EQ(y["files"][1].as<std::string>(), "victims.txt");
}

TEST(VictimsTxt, ReadsBackAsLandmarksAndRefusesWhatIsNotItsLayout) {
  const auto rows = ParseVictimsTxt(
      FormatVictimsTxt({Victim(3, 12.345, -0.004), Victim(11, 1, 2.5)}), "victims.txt");
  ASSERT_TRUE(rows.ok()) << rows.error().Message();
  ASSERT_EQ(rows->size(), 2u);
  EXPECT_EQ((*rows)[0].type, "victim");
  EXPECT_EQ((*rows)[0].id, 3);
  EXPECT_NEAR((*rows)[0].world_p.x, 12.35, 1e-12);  // as written: 2 decimals
  EXPECT_NEAR((*rows)[1].world_p.y, 2.5, 1e-12);
  EXPECT_FALSE(ParseVictimsTxt("3, 1.00, 2.00, 0, VictRFID\n", "v").ok());  // no END
  const auto bad = ParseVictimsTxt("3, 1.00, x, 0, VictRFID\nEND\n", "v");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().Message().find("v:1"), std::string::npos) << bad.error().Message();
  EXPECT_FALSE(ParseVictimsTxt("3, 1.00, 2.00\nEND\n", "v").ok());  // no z, no method
}

TEST(TagsCsv, ReadsBackAsLandmarks) {
  const mapping::TagEstimate dropped{10001, {5.25, 6.5}, 2, "Robot, 3", geometry::Point2{5.2, 6.4},
                                     88.25};
  const auto rows = ParseTagsCsv(FormatTagsCsv({dropped}), "tags.csv");
  ASSERT_TRUE(rows.ok()) << rows.error().Message();
  ASSERT_EQ(rows->size(), 1u);
  EXPECT_EQ((*rows)[0].type, "rfid");
  EXPECT_EQ((*rows)[0].id, 10001);
  EXPECT_NEAR((*rows)[0].world_p.x, 5.25, 1e-12);
  EXPECT_FALSE(ParseTagsCsv("type,id,x,y\n", "t").ok());
}

}  // namespace
}  // namespace manifold::io

#include "io/geojson.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>

#include "io/atomic_file.h"
#include "support/files.h"

namespace manifold::io {
namespace {

mapping::RobotPath Path() {
  mapping::RobotPath p{"Robot \"1\"", {}};
  for (int i = 0; i < 4; ++i) p.poses.push_back({10.0 + i, geometry::SE2(1.0 + i, 2.0, 0.0)});
  return p;
}

std::vector<mapping::VictimEstimate> Victims() {
  mapping::VictimEstimate v{4, "Victim4", "dead", "VictRFID", {16.5, 8.25}, {}};
  v.sightings = {{12.5, "Robot1", {16.5, 8.25}}};
  return {v};
}

std::vector<mapping::TagEstimate> Tags() {
  return {{7, {1.0, 2.0}, 3, "", std::nullopt, std::nullopt},
          {10001, {5.25, 6.5}, 2, "Robot3", geometry::Point2{5.2, 6.4}, 88.25}};
}

TEST(GeoJson, PathsAreLineStringsWithTheirLength) {
  const YAML::Node j = YAML::Load(FormatPathsGeoJson({Path()}));
  EXPECT_EQ(j["type"].as<std::string>(), "FeatureCollection");
  ASSERT_EQ(j["features"].size(), 1u);
  const YAML::Node f = j["features"][0];
  EXPECT_EQ(f["geometry"]["type"].as<std::string>(), "LineString");
  ASSERT_EQ(f["geometry"]["coordinates"].size(), 4u);
  EXPECT_NEAR(f["geometry"]["coordinates"][3][0].as<double>(), 4.0, 1e-9);
  EXPECT_NEAR(f["geometry"]["coordinates"][3][1].as<double>(), 2.0, 1e-9);
  EXPECT_EQ(f["properties"]["robot"].as<std::string>(), "Robot \"1\"");
  EXPECT_NEAR(f["properties"]["distance_m"].as<double>(), 3.0, 1e-9);
  EXPECT_NEAR(f["properties"]["end_time_s"].as<double>(), 13.0, 1e-9);
}

TEST(GeoJson, VictimsAndTagsArePointsWithTheReportsFields) {
  const YAML::Node v = YAML::Load(FormatVictimsGeoJson(Victims()));
  const YAML::Node f = v["features"][0];
  EXPECT_EQ(f["geometry"]["type"].as<std::string>(), "Point");
  EXPECT_NEAR(f["geometry"]["coordinates"][0].as<double>(), 16.5, 1e-9);
  EXPECT_EQ(f["properties"]["id"].as<int>(), 4);
  EXPECT_EQ(f["properties"]["status"].as<std::string>(), "dead");
  EXPECT_NEAR(f["properties"]["first_seen_s"].as<double>(), 12.5, 1e-9);
  const YAML::Node t = YAML::Load(FormatTagsGeoJson(Tags()));
  ASSERT_EQ(t["features"].size(), 2u);
  EXPECT_EQ(t["features"][0]["properties"]["source"].as<std::string>(), "world");
  EXPECT_TRUE(t["features"][0]["properties"]["dropped_by"].IsNull());
  EXPECT_EQ(t["features"][1]["properties"]["dropped_by"].as<std::string>(), "Robot3");
}

TEST(GeoJson, EscapesStrings) { EXPECT_EQ(JsonString("a\"b\\c\n"), "\"a\\\"b\\\\c\\u000a\""); }

TEST(GeoJson, GdalReadsEveryFile) {
  if (std::system("command -v ogrinfo >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "ogrinfo (Debian gdal-bin) is not installed";
  }
  const auto dir = manifold::testing::FreshTestDir("geojson");
  const std::pair<std::string, std::string> files[] = {
      {"paths.geojson", FormatPathsGeoJson({Path(), Path()})},
      {"victims.geojson", FormatVictimsGeoJson(Victims())},
      {"tags.geojson", FormatTagsGeoJson(Tags())}};
  const char* counts[] = {"Feature Count: 2", "Feature Count: 1", "Feature Count: 2"};
  for (int i = 0; i < 3; ++i) {
    const std::string path = (dir / files[i].first).string();
    ASSERT_TRUE(WriteFileAtomically(path, files[i].second));
    std::string out;
    FILE* p = ::popen(("ogrinfo -ro -al -so '" + path + "' 2>&1").c_str(), "r");
    ASSERT_NE(p, nullptr);
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    EXPECT_EQ(::pclose(p), 0) << out;
    EXPECT_NE(out.find(counts[i]), std::string::npos) << out;
  }
}

}  // namespace
}  // namespace manifold::io

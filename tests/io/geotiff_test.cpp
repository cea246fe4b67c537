#include "io/geotiff.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "io/atomic_file.h"
#include "support/files.h"

namespace manifold::io {
namespace {

std::filesystem::path TempDir() { return manifold::testing::FreshTestDir("geotiff"); }

bool HaveGdal() { return std::system("command -v gdalinfo >/dev/null 2>&1") == 0; }

// stdout of a shell command.
std::string Shell(const std::string& command) {
  std::string out;
  FILE* p = ::popen(command.c_str(), "r");
  if (p == nullptr) return out;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  ::pclose(p);
  return out;
}

// gdalinfo's JSON (YAML 1.2 reads JSON).
YAML::Node GdalInfo(const std::filesystem::path& file) {
  return YAML::Load(Shell("gdalinfo -json '" + file.string() + "' 2>/dev/null"));
}

// A 7 x 5 picture whose pixels say where they are: (row, col) = (10 * row + col).
cv::Mat Numbered(int channels) {
  cv::Mat img(5, 7, channels == 3 ? CV_8UC3 : CV_8UC1);
  for (int r = 0; r < img.rows; ++r) {
    for (int c = 0; c < img.cols; ++c) {
      const auto v = static_cast<std::uint8_t>(10 * r + c);
      if (channels == 3) {
        img.at<cv::Vec3b>(r, c) = cv::Vec3b(v, 100, static_cast<std::uint8_t>(200 - v));  // BGR
      } else {
        img.at<std::uint8_t>(r, c) = v;
      }
    }
  }
  return img;
}

constexpr double kTol = 1e-9;  // metres; the file stores doubles

void ExpectGeoTransform(const YAML::Node& info, double x0, double y0, double px) {
  ASSERT_TRUE(info["geoTransform"]) << "no geoTransform in gdalinfo's answer";
  const YAML::Node gt = info["geoTransform"];
  EXPECT_NEAR(gt[0].as<double>(), x0, kTol);
  EXPECT_NEAR(gt[1].as<double>(), px, kTol);
  EXPECT_NEAR(gt[2].as<double>(), 0.0, kTol);
  EXPECT_NEAR(gt[3].as<double>(), y0, kTol);
  EXPECT_NEAR(gt[4].as<double>(), 0.0, kTol);
  EXPECT_NEAR(gt[5].as<double>(), -px, kTol);
}

TEST(WorldFile, NamesThePixelSizeAndTheCentreOfTheTopLeftPixel) {
  const GeoReference ref{{-2.5, 31.0}, 0.04, 0};
  std::istringstream in(FormatWorldFile(ref));
  double v[6];
  for (double& x : v) ASSERT_TRUE(in >> x);
  EXPECT_NEAR(v[0], 0.04, 1e-12);
  EXPECT_NEAR(v[1], 0.0, 1e-12);
  EXPECT_NEAR(v[2], 0.0, 1e-12);
  EXPECT_NEAR(v[3], -0.04, 1e-12);
  EXPECT_NEAR(v[4], -2.48, 1e-12);
  EXPECT_NEAR(v[5], 30.98, 1e-12);
}

TEST(WorldFile, PathReplacesTheExtension) {
  EXPECT_EQ(WorldFilePath("out/report/jury.tif"), "out/report/jury.tfw");
  EXPECT_EQ(WorldFilePath("a.b/map"), "a.b/map.tfw");
}

TEST(GeoTiff, RejectsWhatItCannotWrite) {
  EXPECT_FALSE(EncodeGeoTiff(cv::Mat(), {}).ok());
  EXPECT_FALSE(EncodeGeoTiff(cv::Mat(3, 3, CV_16UC1, cv::Scalar(0)), {}).ok());
  EXPECT_FALSE(EncodeGeoTiff(cv::Mat(3, 3, CV_8UC1, cv::Scalar(0)), {{0, 0}, 0.0, 0}).ok());
}

TEST(GeoTiff, WritesTheTiffAndItsWorldFile) {
  const auto dir = TempDir();
  const GeoReference ref{{1.25, 9.5}, 1.0 / 30.0, 0};
  ASSERT_TRUE(WriteGeoTiff(Numbered(1), ref, (dir / "map.tif").string()));
  const auto tfw = ReadFile((dir / "map.tfw").string());
  ASSERT_TRUE(tfw.ok());
  EXPECT_EQ(*tfw, FormatWorldFile(ref));
  const cv::Mat back = cv::imread((dir / "map.tif").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(back.type(), CV_8UC1);
  EXPECT_EQ(cv::countNonZero(back != Numbered(1)), 0);
}

TEST(GeoTiff, GdalReadsTheLocalFramePixelSizeAndOrigin) {
  if (!HaveGdal()) GTEST_SKIP() << "gdalinfo (Debian gdal-bin) is not installed";
  const auto dir = TempDir();
  const GeoReference ref{{-3.2, 27.45}, 1.0 / 30.0, 0};
  ASSERT_TRUE(WriteGeoTiff(Numbered(3), ref, (dir / "jury.tif").string()));
  const YAML::Node info = GdalInfo(dir / "jury.tif");
  ASSERT_TRUE(info.IsMap()) << "gdalinfo gave no JSON";
  EXPECT_EQ(info["size"][0].as<int>(), 7);
  EXPECT_EQ(info["size"][1].as<int>(), 5);
  EXPECT_EQ(info["bands"].size(), 3u);
  ExpectGeoTransform(info, -3.2, 27.45, 1.0 / 30.0);
  const std::string wkt = info["coordinateSystem"]["wkt"].as<std::string>("");
  EXPECT_NE(wkt.find("ENGCRS"), std::string::npos) << wkt;
  EXPECT_NE(wkt.find("metre"), std::string::npos) << wkt;
  // The bottom-right corner: 7 and 5 pixels of 1/30 m from the top-left one.
  const YAML::Node lr = info["cornerCoordinates"]["lowerRight"];
  EXPECT_NEAR(lr[0].as<double>(), -3.2 + 7.0 / 30.0, 1e-6);
  EXPECT_NEAR(lr[1].as<double>(), 27.45 - 5.0 / 30.0, 1e-6);
}

TEST(GeoTiff, GdalReadsTheColoursInRgbOrder) {
  if (!HaveGdal()) GTEST_SKIP() << "gdalinfo (Debian gdal-bin) is not installed";
  const auto dir = TempDir();
  ASSERT_TRUE(WriteGeoTiff(Numbered(3), {{0.0, 0.0}, 0.5, 0}, (dir / "c.tif").string()));
  // Pixel (col 3, row 2) is BGR (23, 100, 177): red 177, green 100, blue 23.
  const std::string v = Shell("gdallocationinfo -valonly '" + (dir / "c.tif").string() + "' 3 2");
  EXPECT_EQ(v, "177\n100\n23\n");
}

TEST(GeoTiff, GdalReadsAProjectedCrsWhenOneIsGiven) {
  if (!HaveGdal()) GTEST_SKIP() << "gdalinfo (Debian gdal-bin) is not installed";
  const auto dir = TempDir();
  const GeoReference ref{{448250.0, 5411950.5}, 0.05, 32631};  // UTM zone 31N
  ASSERT_TRUE(WriteGeoTiff(Numbered(1), ref, (dir / "utm.tif").string()));
  const YAML::Node info = GdalInfo(dir / "utm.tif");
  ASSERT_TRUE(info.IsMap()) << "gdalinfo gave no JSON";
  ExpectGeoTransform(info, 448250.0, 5411950.5, 0.05);
  const std::string wkt = info["coordinateSystem"]["wkt"].as<std::string>("");
  EXPECT_NE(wkt.find("UTM zone 31N"), std::string::npos) << wkt;
}

TEST(WorldFile, GdalPlacesAPlainPictureByItsWorldFile) {
  if (!HaveGdal()) GTEST_SKIP() << "gdalinfo (Debian gdal-bin) is not installed";
  const auto dir = TempDir();
  const GeoReference ref{{12.0, -4.0}, 0.1, 0};
  ASSERT_TRUE(cv::imwrite((dir / "pic.png").string(), Numbered(1)));
  ASSERT_TRUE(WriteFileAtomically((dir / "pic.wld").string(), FormatWorldFile(ref)));
  ExpectGeoTransform(GdalInfo(dir / "pic.png"), 12.0, -4.0, 0.1);
}

}  // namespace
}  // namespace manifold::io

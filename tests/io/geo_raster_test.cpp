// A raster written by WriteGeoTiff reads back with its pixels and its place.
#include "io/geo_raster.h"

#include <gtest/gtest.h>

#include "io/atomic_file.h"
#include "support/files.h"

namespace manifold::io {
namespace {

TEST(GeoRaster, ReadsBackWhatWriteGeoTiffWrote) {
  const auto dir = manifold::testing::FreshTestDir("geo_raster");
  cv::Mat img(4, 6, CV_8UC3, cv::Scalar(255, 0, 0));
  img.at<cv::Vec3b>(1, 2) = {0, 255, 0};
  const GeoReference ref{{-3.5, 8.25}, 0.05, 0};
  ASSERT_TRUE(WriteGeoTiff(img, ref, (dir / "a.tif").string()));
  const auto r = ReadGeoRaster((dir / "a.tif").string());
  ASSERT_TRUE(r.ok()) << r.error().Message();
  EXPECT_EQ(r->image.type(), CV_8UC3);
  EXPECT_EQ(r->image.cols, 6);
  EXPECT_EQ(r->image.at<cv::Vec3b>(1, 2), cv::Vec3b(0, 255, 0));
  EXPECT_EQ(r->image.at<cv::Vec3b>(0, 0), cv::Vec3b(255, 0, 0));
  EXPECT_NEAR(r->ref.pixel_size_m, 0.05, 1e-12);
  EXPECT_NEAR(r->ref.top_left_world.x, -3.5, 1e-9);
  EXPECT_NEAR(r->ref.top_left_world.y, 8.25, 1e-9);
}

TEST(GeoRaster, RefusesRotatedWorldFilesAndMissingFiles) {
  EXPECT_FALSE(ParseWorldFile("0.05\n0.01\n0\n-0.05\n1\n2\n", "r.tfw").ok());
  EXPECT_FALSE(ParseWorldFile("0.05\n0\n0\n", "short.tfw").ok());
  EXPECT_TRUE(ParseWorldFile("0.05\n0\n0\n-0.05\n1\n2\n", "ok.tfw").ok());
  EXPECT_FALSE(ReadGeoRaster("/nonexistent/x.tif").ok());
}

}  // namespace
}  // namespace manifold::io

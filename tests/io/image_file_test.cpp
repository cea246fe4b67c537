#include "io/image_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include "support/files.h"

namespace manifold::io {
namespace {

std::filesystem::path TempDir() {  // not created yet
  return manifold::testing::FreshTestDir("image_file") / "dir";
}

TEST(WritePng, WritesALosslessPngCreatingFolders) {
  const auto dir = TempDir();
  cv::Mat img(17, 23, CV_8UC3);
  cv::randu(img, cv::Scalar::all(0), cv::Scalar::all(256));
  const std::string path = (dir / "a" / "b" / "map.png").string();
  ASSERT_TRUE(WritePng(img, path));
  const cv::Mat back = cv::imread(path, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(back.type(), CV_8UC3);
  ASSERT_EQ(back.size(), img.size());
  EXPECT_EQ(cv::norm(back, img, cv::NORM_INF), 0.0);
  cv::Mat grey(5, 4, CV_8UC1, cv::Scalar(205));
  ASSERT_TRUE(WritePng(grey, path));  // replaces the old file
  EXPECT_EQ(cv::imread(path, cv::IMREAD_UNCHANGED).type(), CV_8UC1);
  std::filesystem::remove_all(dir);
}

TEST(WritePng, RefusesImagesPngCannotHoldAndWritesNothing) {
  const auto dir = TempDir();
  const std::string path = (dir / "bad.png").string();
  EXPECT_FALSE(WritePng(cv::Mat(3, 3, CV_32FC1, cv::Scalar(0.5)), path).ok());
  EXPECT_FALSE(WritePng(cv::Mat(), path).ok());
  EXPECT_FALSE(std::filesystem::exists(path));
  const auto png = EncodePng(cv::Mat(2, 2, CV_8UC4, cv::Scalar(1, 2, 3, 4)));
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png->substr(1, 3), "PNG");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace manifold::io

// Image headers read before decoding: the sizes OpenCV's own encoders write, PGM comments, and
// malformed headers as errors; ReadGrayImage refuses what claims too many pixels.
#include "io/image_header.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "io/atomic_file.h"
#include "io/image_file.h"
#include "support/files.h"

namespace manifold::io {
namespace {

std::string Encoded(const cv::Mat& img, const char* ext) {
  std::vector<uchar> bytes;
  EXPECT_TRUE(cv::imencode(ext, img, bytes));
  return std::string(bytes.begin(), bytes.end());
}

TEST(ReadImageHeader, GivesTheSizeOpenCvsEncodersWrite) {
  const cv::Mat img(37, 123, CV_8UC1, cv::Scalar(200));
  for (const char* ext : {".pgm", ".png"}) {
    const auto h = ReadImageHeader(Encoded(img, ext));
    ASSERT_TRUE(h.ok()) << ext << ": " << h.error().what;
    EXPECT_EQ(h->width, 123) << ext;
    EXPECT_EQ(h->height, 37) << ext;
    EXPECT_EQ(h->png, std::string(ext) == ".png");
  }
  const auto commented = ReadImageHeader("P5\n# CREATOR: map_saver\n# two\n820 620\n255\n");
  ASSERT_TRUE(commented.ok());
  EXPECT_EQ(commented->width, 820);
  EXPECT_EQ(commented->height, 620);
  EXPECT_TRUE(ReadImageHeader("P2 3 2 15 0 1 2 3 4 5").ok());
}

TEST(ReadImageHeader, AnythingElseOrAMalformedHeaderIsAnError) {
  EXPECT_FALSE(ReadImageHeader("").ok());
  EXPECT_FALSE(ReadImageHeader("GIF89a").ok());
  EXPECT_FALSE(ReadImageHeader("P6\n3 2\n255\n").ok());          // colour PPM
  EXPECT_FALSE(ReadImageHeader("P5\n3\n").ok());                 // no height
  EXPECT_FALSE(ReadImageHeader("P5\n3 2\n0\n").ok());            // maxval 0
  EXPECT_FALSE(ReadImageHeader("P5\n12345678901 2\n255\n").ok());  // more than 9 digits
  EXPECT_FALSE(ReadImageHeader("\x89PNG\r\n\x1a\n\0\0\0\x0dIHD").ok());
}

TEST(ReadGrayImage, RefusesAnImageClaimingMorePixelsThanAllowed) {
  const auto dir = manifold::testing::FreshTestDir("image_header");
  const std::string path = (dir / "a.png").string();
  ASSERT_TRUE(WriteFileAtomically(path, Encoded(cv::Mat(40, 50, CV_8UC1, cv::Scalar(7)), ".png")));
  cv::Mat img;
  ASSERT_TRUE(ReadGrayImage(path, &img).ok());
  EXPECT_EQ(img.cols, 50);
  EXPECT_EQ(img.at<std::uint8_t>(3, 4), 7);
  const Status small = ReadGrayImage(path, &img, 1999);
  ASSERT_FALSE(small.ok());
  EXPECT_NE(small.error().what.find("50 x 40 pixels"), std::string::npos) << small.error().what;
  const std::string lie = (dir / "lie.pgm").string();
  ASSERT_TRUE(WriteFileAtomically(lie, "P5\n100000 100000\n255\n\x01"));
  EXPECT_FALSE(ReadGrayImage(lie, &img).ok());
  const std::string short_body = (dir / "short.pgm").string();
  ASSERT_TRUE(WriteFileAtomically(short_body, "P5\n10 10\n255\n\x01\x02"));
  const Status truncated = ReadGrayImage(short_body, &img);
  ASSERT_FALSE(truncated.ok());  // OpenCV cannot decode it: an error, not an exception
  EXPECT_EQ(truncated.error().where, short_body);
}

}  // namespace
}  // namespace manifold::io

#include "io/image_file.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "io/atomic_file.h"
#include "io/image_header.h"

namespace manifold::io {

Result<std::string> EncodePng(const cv::Mat& image) {
  if (image.empty()) return Error{"cannot encode an empty image as PNG", "EncodePng"};
  if (image.depth() != CV_8U ||
      (image.channels() != 1 && image.channels() != 3 && image.channels() != 4)) {
    return Error{"PNG needs an 8-bit image with 1, 3 or 4 channels, got type " +
                     std::to_string(image.type()),
                 "EncodePng"};
  }
  std::vector<uchar> bytes;
  if (!cv::imencode(".png", image, bytes)) {
    return Error{"OpenCV could not encode the image as PNG", "EncodePng"};
  }
  return std::string(bytes.begin(), bytes.end());
}

Status ReadGrayImage(const std::string& path, cv::Mat* image, std::size_t max_pixels) {
  Result<std::string> bytes = ReadFile(path);
  if (!bytes.ok()) return bytes.error();
  Result<ImageHeader> header = ReadImageHeader(*bytes);
  if (!header.ok()) return header.error().In(path);
  const double pixels = static_cast<double>(header->width) * static_cast<double>(header->height);
  if (header->width <= 0 || header->height <= 0 || pixels > static_cast<double>(max_pixels)) {
    return Error{"image of " + std::to_string(header->width) + " x " +
                     std::to_string(header->height) + " pixels: not 1 to " +
                     std::to_string(max_pixels) + " pixels",
                 path};
  }
  const std::vector<uchar> data(bytes->begin(), bytes->end());
  try {
    *image = cv::imdecode(data, cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception&) {
    image->release();
  }
  if (image->empty()) return Error{"not a readable PGM/PNG image", path};
  return OkStatus();
}

Status WritePng(const cv::Mat& image, const std::string& path) {
  Result<std::string> png = EncodePng(image);
  if (!png.ok()) return png.error().In(path);
  return WriteFileAtomically(path, *png);
}

}  // namespace manifold::io

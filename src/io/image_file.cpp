#include "io/image_file.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "io/atomic_file.h"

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

Status WritePng(const cv::Mat& image, const std::string& path) {
  Result<std::string> png = EncodePng(image);
  if (!png.ok()) return png.error().In(path);
  return WriteFileAtomically(path, *png);
}

}  // namespace manifold::io

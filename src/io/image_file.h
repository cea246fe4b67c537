// Writing images (maps, annotated pictures) to disk: encoded in memory by OpenCV, then written
// atomically (io/atomic_file.h), so a reader never sees a half-written picture.
// cv::Mat is only forward-declared; callers hold one already.
#pragma once

#include <string>

#include "common/result.h"

namespace cv {
class Mat;
}

namespace manifold::io {

// PNG bytes of an 8-bit 1-, 3- or 4-channel image; an error for anything else.
Result<std::string> EncodePng(const cv::Mat& image);

// Encodes `image` as PNG and writes it to `path` atomically (parent folders are created).
Status WritePng(const cv::Mat& image, const std::string& path);

}  // namespace manifold::io

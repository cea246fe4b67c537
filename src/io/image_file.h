// Writing images (maps, annotated pictures) to disk: encoded in memory by OpenCV, then written
// atomically (io/atomic_file.h), so a reader never sees a half-written picture. Reading the
// maps and worlds back: the header is checked (image_header.h) before OpenCV decodes anything.
// cv::Mat is only forward-declared; callers hold one already.
#pragma once

#include <cstddef>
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

// Images read are at most this many pixels (a 5792 x 5792 map; the grids' max_cells).
inline constexpr std::size_t kMaxImagePixels = std::size_t{1} << 25;

// Reads a PGM or PNG file into an 8-bit grayscale image, once its header (image_header.h)
// claims at most max_pixels; errors name the path (not found, a directory, too large, not a
// PGM/PNG, undecodable).
Status ReadGrayImage(const std::string& path, cv::Mat* image,
                     std::size_t max_pixels = kMaxImagePixels);

}  // namespace manifold::io

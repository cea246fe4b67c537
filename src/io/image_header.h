// The size an image claims in its header, read before anything is decoded (issue 13: a PGM
// whose header claims 100000 x 100000 aborted `manifold sim` and `eval map` inside OpenCV):
// the PGM header (P2 / P5: magic, width, height, maxval, '#' comments between) or the PNG IHDR
// chunk (signature, then width and height as big-endian 32-bit numbers). Pure.
#pragma once

#include <cstdint>
#include <string_view>

#include "common/result.h"

namespace manifold::io {

struct ImageHeader {
  std::int64_t width = 0;
  std::int64_t height = 0;
  bool png = false;  // else a PGM
};

// The header of a PGM or PNG image; an Error (what only) for anything else or a malformed one.
Result<ImageHeader> ReadImageHeader(std::string_view bytes);

}  // namespace manifold::io

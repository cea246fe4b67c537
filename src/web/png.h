// PNG encoding of the web map (ISO/IEC 15948, "Portable Network Graphics"): a 2-bit palette
// image, three colours (unknown, free, occupied), top row = highest y so the picture reads like
// the map_server image. The page draws it as it is; the palette is the page's legend.
// Pure; zlib does the deflate.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "web/map_image.h"

namespace manifold::web {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

// Indexed by MapCell.
inline constexpr std::array<Rgb, 3> kMapPalette = {{
    {200, 204, 210},  // unknown: grey
    {255, 255, 255},  // free: white
    {31, 36, 48},     // occupied: near black
}};

// The PNG file's bytes; compression_level 1 (fast) .. 9 (small). An empty image gives "".
std::string EncodeMapPng(const MapImage& image, int compression_level = 3);

}  // namespace manifold::web

#include "io/image_header.h"

#include <cctype>
#include <string>

namespace manifold::io {

namespace {

constexpr std::string_view kPngSignature = "\x89PNG\r\n\x1a\n";

// Skips whitespace and '#' comments (to the end of their line) of a PGM header.
void SkipSpace(std::string_view bytes, std::size_t& i) {
  while (i < bytes.size()) {
    if (bytes[i] == '#') {
      while (i < bytes.size() && bytes[i] != '\n') ++i;
    } else if (std::isspace(static_cast<unsigned char>(bytes[i]))) {
      ++i;
    } else {
      return;
    }
  }
}

// A decimal number of a PGM header (at most 9 digits), or -1.
std::int64_t PgmNumber(std::string_view bytes, std::size_t& i) {
  SkipSpace(bytes, i);
  std::int64_t v = 0;
  int digits = 0;
  while (i < bytes.size() && std::isdigit(static_cast<unsigned char>(bytes[i]))) {
    if (++digits > 9) return -1;
    v = v * 10 + (bytes[i++] - '0');
  }
  return digits == 0 ? -1 : v;
}

std::int64_t BigEndian32(std::string_view b, std::size_t at) {
  std::int64_t v = 0;
  for (std::size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(b[at + k]);
  return v;
}

}  // namespace

Result<ImageHeader> ReadImageHeader(std::string_view bytes) {
  if (bytes.substr(0, kPngSignature.size()) == kPngSignature) {
    // The IHDR chunk comes first: length (4), "IHDR", width (4), height (4).
    if (bytes.size() < 24 || bytes.substr(12, 4) != "IHDR") {
      return Error{"a PNG without its IHDR header", ""};
    }
    return ImageHeader{BigEndian32(bytes, 16), BigEndian32(bytes, 20), true};
  }
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '2')) {
    return Error{"not a PGM (P5 or P2) or PNG image", ""};
  }
  std::size_t i = 2;
  const std::int64_t w = PgmNumber(bytes, i), h = PgmNumber(bytes, i), max = PgmNumber(bytes, i);
  if (w < 0 || h < 0 || max <= 0 || max > 65535) {
    return Error{"a PGM whose header has no valid width, height and maximum value", ""};
  }
  return ImageHeader{w, h, false};
}

}  // namespace manifold::io

#include "web/png.h"

#include <zlib.h>

#include <algorithm>
#include <string_view>
#include <vector>

namespace manifold::web {

namespace {

void AppendU32(std::string* out, std::uint32_t v) {
  out->push_back(static_cast<char>(v >> 24));
  out->push_back(static_cast<char>(v >> 16));
  out->push_back(static_cast<char>(v >> 8));
  out->push_back(static_cast<char>(v));
}

// length, type, data, CRC-32 of type + data.
void AppendChunk(std::string* out, std::string_view type, std::string_view data) {
  AppendU32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t type_at = out->size();
  out->append(type);
  out->append(data);
  const auto* bytes = reinterpret_cast<const Bytef*>(out->data() + type_at);
  const uLong crc = crc32(0L, bytes, static_cast<uInt>(out->size() - type_at));
  AppendU32(out, static_cast<std::uint32_t>(crc));
}

// Filter byte 0 ("None") then the row packed 4 pixels a byte, first pixel in the high bits;
// PNG rows run top to bottom, the image's rows bottom to top.
std::vector<Bytef> PackRows(const MapImage& image) {
  const std::size_t stride = 1 + (static_cast<std::size_t>(image.width) + 3) / 4;
  std::vector<Bytef> raw(stride * static_cast<std::size_t>(image.height), 0);
  for (int r = 0; r < image.height; ++r) {
    const std::uint8_t* cells =
        &image.cells[static_cast<std::size_t>(image.height - 1 - r) * image.width];
    Bytef* row = &raw[static_cast<std::size_t>(r) * stride + 1];
    for (int x = 0; x < image.width; ++x) {
      const int shift = 6 - 2 * (x % 4);
      row[x / 4] = static_cast<Bytef>(row[x / 4] | (std::min<std::uint8_t>(cells[x], 2) << shift));
    }
  }
  return raw;
}

}  // namespace

std::string EncodeMapPng(const MapImage& image, int compression_level) {
  if (image.empty()) return {};
  const std::vector<Bytef> raw = PackRows(image);
  uLongf packed_size = compressBound(static_cast<uLong>(raw.size()));
  std::string packed(packed_size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(packed.data()), &packed_size, raw.data(),
                static_cast<uLong>(raw.size()), std::clamp(compression_level, 1, 9)) != Z_OK) {
    return {};  // only on out-of-memory
  }
  packed.resize(packed_size);

  std::string ihdr;
  AppendU32(&ihdr, static_cast<std::uint32_t>(image.width));
  AppendU32(&ihdr, static_cast<std::uint32_t>(image.height));
  ihdr +=
      std::string("\x02\x03\x00\x00\x00", 5);  // 2-bit, palette, deflate, adaptive, no interlace
  std::string plte;
  for (const Rgb& c : kMapPalette) {
    plte.push_back(static_cast<char>(c.r));
    plte.push_back(static_cast<char>(c.g));
    plte.push_back(static_cast<char>(c.b));
  }

  std::string png("\x89PNG\r\n\x1a\n", 8);
  AppendChunk(&png, "IHDR", ihdr);
  AppendChunk(&png, "PLTE", plte);
  AppendChunk(&png, "IDAT", packed);
  AppendChunk(&png, "IEND", {});
  return png;
}

}  // namespace manifold::web

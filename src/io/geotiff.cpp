#include "io/geotiff.h"

#include <geotiffio.h>
#include <tiffio.h>
#include <xtiffio.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <opencv2/core.hpp>
#include <vector>

#include "io/atomic_file.h"

namespace manifold::io {
namespace {

// A growable in-memory file for TIFFClientOpen, so the bytes can be written atomically.
struct MemoryFile {
  std::string bytes;
  std::size_t pos = 0;
  std::string error;  // libtiff's first error message
};

tmsize_t MemRead(thandle_t h, void* buf, tmsize_t size) {
  auto* f = static_cast<MemoryFile*>(h);
  const std::size_t n =
      std::min<std::size_t>(size, f->bytes.size() - std::min(f->pos, f->bytes.size()));
  std::memcpy(buf, f->bytes.data() + f->pos, n);
  f->pos += n;
  return static_cast<tmsize_t>(n);
}

tmsize_t MemWrite(thandle_t h, void* buf, tmsize_t size) {
  auto* f = static_cast<MemoryFile*>(h);
  const std::size_t n = static_cast<std::size_t>(size);
  if (f->pos + n > f->bytes.size()) f->bytes.resize(f->pos + n);
  std::memcpy(f->bytes.data() + f->pos, buf, n);
  f->pos += n;
  return size;
}

toff_t MemSeek(thandle_t h, toff_t off, int whence) {
  auto* f = static_cast<MemoryFile*>(h);
  const auto base = whence == SEEK_CUR ? f->pos : whence == SEEK_END ? f->bytes.size() : 0;
  f->pos = static_cast<std::size_t>(base + off);
  return f->pos;
}

int MemClose(thandle_t) { return 0; }
toff_t MemSize(thandle_t h) { return static_cast<MemoryFile*>(h)->bytes.size(); }
int MemMap(thandle_t, void**, toff_t*) { return 0; }  // no mapping: libtiff reads instead
void MemUnmap(thandle_t, void*, toff_t) {}

int KeepError(TIFF*, void* user, const char* module, const char* fmt, va_list ap) {
  auto* f = static_cast<MemoryFile*>(user);
  if (f->error.empty()) {
    char buf[512];
    std::vsnprintf(buf, sizeof buf, fmt, ap);
    f->error = std::string(module != nullptr ? module : "libtiff") + ": " + buf;
  }
  return 1;
}
int IgnoreWarning(TIFF*, void*, const char*, const char*, va_list) { return 1; }

TIFF* OpenMemoryTiff(MemoryFile& file) {
  static std::once_flag registered;
  std::call_once(registered, [] { XTIFFInitialize(); });  // the GeoTIFF tags, once per process
  TIFFOpenOptions* options = TIFFOpenOptionsAlloc();
  TIFFOpenOptionsSetErrorHandlerExtR(options, KeepError, &file);
  TIFFOpenOptionsSetWarningHandlerExtR(options, IgnoreWarning, &file);
  TIFF* tif = TIFFClientOpenExt("memory.tif", "w", &file, MemRead, MemWrite, MemSeek, MemClose,
                                MemSize, MemMap, MemUnmap, options);
  TIFFOpenOptionsFree(options);
  return tif;
}

void SetBaseTags(TIFF* tif, const cv::Mat& image) {
  const bool rgb = image.channels() == 3;
  TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, static_cast<std::uint32_t>(image.cols));
  TIFFSetField(tif, TIFFTAG_IMAGELENGTH, static_cast<std::uint32_t>(image.rows));
  TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, 8);
  TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, rgb ? 3 : 1);
  TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, rgb ? PHOTOMETRIC_RGB : PHOTOMETRIC_MINISBLACK);
  TIFFSetField(tif, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
  TIFFSetField(tif, TIFFTAG_ORIENTATION, ORIENTATION_TOPLEFT);
  TIFFSetField(tif, TIFFTAG_COMPRESSION, COMPRESSION_LZW);
  TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, TIFFDefaultStripSize(tif, 0));
  TIFFSetField(tif, TIFFTAG_SOFTWARE, "manifold");
}

// Tie point (0, 0) -> top-left corner, the pixel scale, and the GeoKeys of the frame.
bool SetGeoTags(TIFF* tif, const GeoReference& ref) {
  double tie[6] = {0.0, 0.0, 0.0, ref.top_left_world.x, ref.top_left_world.y, 0.0};
  double scale[3] = {ref.pixel_size_m, ref.pixel_size_m, 0.0};
  TIFFSetField(tif, TIFFTAG_GEOTIEPOINTS, 6, tie);
  TIFFSetField(tif, TIFFTAG_GEOPIXELSCALE, 3, scale);
  GTIF* gtif = GTIFNew(tif);
  if (gtif == nullptr) return false;
  GTIFKeySet(gtif, GTRasterTypeGeoKey, TYPE_SHORT, 1, RasterPixelIsArea);
  if (ref.projected_epsg != 0) {
    GTIFKeySet(gtif, GTModelTypeGeoKey, TYPE_SHORT, 1, ModelTypeProjected);
    GTIFKeySet(gtif, ProjectedCSTypeGeoKey, TYPE_SHORT, 1, ref.projected_epsg);
  } else {
    GTIFKeySet(gtif, GTModelTypeGeoKey, TYPE_SHORT, 1, KvUserDefined);
    GTIFKeySet(gtif, GTCitationGeoKey, TYPE_ASCII, 0,
               "manifold mission world frame (local engineering CRS, x east, y north, metres)");
    GTIFKeySet(gtif, ProjLinearUnitsGeoKey, TYPE_SHORT, 1, Linear_Meter);
  }
  const bool ok = GTIFWriteKeys(gtif) != 0;
  GTIFFree(gtif);
  return ok;
}

bool WritePixels(TIFF* tif, const cv::Mat& image) {
  std::vector<std::uint8_t> row(static_cast<std::size_t>(image.cols) * image.channels());
  for (int r = 0; r < image.rows; ++r) {
    const std::uint8_t* src = image.ptr<std::uint8_t>(r);
    if (image.channels() == 3) {
      for (int c = 0; c < image.cols; ++c) {  // BGR -> RGB
        row[3 * c] = src[3 * c + 2];
        row[3 * c + 1] = src[3 * c + 1];
        row[3 * c + 2] = src[3 * c];
      }
    } else {
      std::memcpy(row.data(), src, row.size());
    }
    if (TIFFWriteScanline(tif, row.data(), static_cast<std::uint32_t>(r), 0) < 0) return false;
  }
  return true;
}

}  // namespace

std::string FormatWorldFile(const GeoReference& ref) {
  const double s = ref.pixel_size_m;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%.12f\n0.000000000000\n0.000000000000\n%.12f\n%.12f\n%.12f\n", s,
                -s, ref.top_left_world.x + 0.5 * s, ref.top_left_world.y - 0.5 * s);
  return buf;
}

std::string WorldFilePath(const std::string& tiff_path) {
  const std::size_t slash = tiff_path.find_last_of('/');
  const std::size_t dot = tiff_path.find_last_of('.');
  const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  return (has_ext ? tiff_path.substr(0, dot) : tiff_path) + ".tfw";
}

Result<std::string> EncodeGeoTiff(const cv::Mat& image, const GeoReference& ref) {
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3)) {
    return Error{"a GeoTIFF needs a non-empty 8-bit grey or BGR image", "EncodeGeoTiff"};
  }
  if (!(ref.pixel_size_m > 0.0) || !std::isfinite(ref.pixel_size_m)) {
    return Error{"the pixel size must be positive", "EncodeGeoTiff"};
  }
  MemoryFile file;
  TIFF* tif = OpenMemoryTiff(file);
  if (tif == nullptr)
    return Error{"libtiff could not open a memory TIFF: " + file.error, "EncodeGeoTiff"};
  SetBaseTags(tif, image);
  const bool ok = SetGeoTags(tif, ref) && WritePixels(tif, image) && TIFFWriteDirectory(tif) != 0;
  XTIFFClose(tif);
  if (!ok || !file.error.empty()) {
    return Error{"libtiff failed: " + (file.error.empty() ? std::string("unknown") : file.error),
                 "EncodeGeoTiff"};
  }
  return std::move(file.bytes);
}

Status WriteGeoTiff(const cv::Mat& image, const GeoReference& ref, const std::string& tiff_path) {
  Result<std::string> bytes = EncodeGeoTiff(image, ref);
  if (!bytes) return bytes.error().In(tiff_path);
  if (Status s = WriteFileAtomically(tiff_path, *bytes); !s) return s;
  return WriteFileAtomically(WorldFilePath(tiff_path), FormatWorldFile(ref));
}

}  // namespace manifold::io

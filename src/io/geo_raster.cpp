#include "io/geo_raster.h"

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <vector>

#include "io/atomic_file.h"

namespace manifold::io {

Result<GeoReference> ParseWorldFile(const std::string& text, const std::string& where) {
  std::istringstream in(text);
  std::vector<double> v;
  double x = 0.0;
  while (v.size() < 6 && in >> x) v.push_back(x);
  if (v.size() < 6) return Error{"a world file has six numbers", where};
  const double a = v[0], d = v[1], b = v[2], e = v[3], c = v[4], f = v[5];
  if (!(a > 0.0) || std::abs(b) > 1e-12 || std::abs(d) > 1e-12 || std::abs(e + a) > 1e-9 * a) {
    return Error{"only north-up square pixels are supported (A > 0, B = D = 0, E = -A)", where};
  }
  GeoReference ref;
  ref.pixel_size_m = a;
  ref.top_left_world = {c - 0.5 * a, f + 0.5 * a};
  return ref;
}

Result<GeoRaster> ReadGeoRaster(const std::string& tiff_path) {
  auto world = ReadFile(WorldFilePath(tiff_path));
  if (!world) return world.error();
  auto ref = ParseWorldFile(*world, WorldFilePath(tiff_path));
  if (!ref) return ref.error();
  GeoRaster r{cv::imread(tiff_path, cv::IMREAD_UNCHANGED), *ref};
  if (r.image.empty()) return Error{"cannot read the image", tiff_path};
  return r;
}

}  // namespace manifold::io

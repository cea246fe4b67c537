// Reading back a geo-referenced raster written by io/geotiff.h: its pixels (through OpenCV) and
// where it lies, from the ESRI world file (.tfw) beside it (A = pixel size, D = B = 0, E = -A,
// C, F = centre of the top-left pixel). For scoring an exported layer (the jury map's cleared
// cells) against the truth without trusting the writer's own values.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "common/result.h"
#include "io/geotiff.h"

namespace manifold::io {

struct GeoRaster {
  cv::Mat image;  // as stored: CV_8UC1 grey or CV_8UC3 (BGR)
  GeoReference ref;
};

// The six lines of a world file. Rotated or non-square pixels (B, D not 0, E not -A) are errors.
Result<GeoReference> ParseWorldFile(const std::string& text, const std::string& where);

// tiff_path's image and its world file (WorldFilePath). Errors name the file.
Result<GeoRaster> ReadGeoRaster(const std::string& tiff_path);

}  // namespace manifold::io

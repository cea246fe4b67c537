// Geo-referenced rasters for judges and GIS tools: a GeoTIFF (Ritter & Ruth, "GeoTIFF Format
// Specification", rev. 1.0, 1995; OGC GeoTIFF 1.1, 2019) written through libtiff and
// libgeotiff, and an ESRI world file (.tfw) beside it, as the RoboCup Rescue Virtual Robots
// teams handed in their maps (2006-2022).
//
// A raster is placed by the world position of the top-left corner of its top-left pixel and a
// square pixel size; x grows to the right (east), y upwards (north), so image rows go south.
// The GeoTIFF says so with a tie point at pixel (0, 0) and ModelPixelScale (PixelIsArea); the
// world file, whose C and F lines name the centre of the top-left pixel, says the same.
//
// The coordinate system is, by default, a local engineering frame in metres: the mission's
// world frame (ModelType user-defined, linear unit EPSG 9001 metre, GDAL reads it as a LOCAL_CS).
// With an EPSG code of a projected CRS (e.g. a UTM zone), the world coordinates are taken to be
// that CRS's easting and northing instead.
#pragma once

#include <string>

#include "common/result.h"
#include "geometry/se2.h"

namespace cv {
class Mat;
}

namespace manifold::io {

struct GeoReference {
  geometry::Point2 top_left_world;  // corner of the top-left pixel, metres
  double pixel_size_m = 1.0 / 30.0;
  int projected_epsg = 0;  // 0: the local engineering frame
};

// The six lines of the world file: A (pixel size), D, B (0: no rotation), E (-pixel size),
// C, F (centre of the top-left pixel).
std::string FormatWorldFile(const GeoReference& ref);

// "maps/jury.tif" -> "maps/jury.tfw" (the extension replaced, or appended when there is none).
std::string WorldFilePath(const std::string& tiff_path);

// TIFF bytes of an 8-bit grey (CV_8UC1) or colour (CV_8UC3, OpenCV's BGR order; written as RGB)
// image, LZW-compressed, with the GeoTIFF keys of `ref`. An error for other images, a
// non-positive pixel size or a libtiff failure.
Result<std::string> EncodeGeoTiff(const cv::Mat& image, const GeoReference& ref);

// Writes the GeoTIFF to tiff_path and its world file beside it, each atomically.
Status WriteGeoTiff(const cv::Mat& image, const GeoReference& ref, const std::string& tiff_path);

}  // namespace manifold::io

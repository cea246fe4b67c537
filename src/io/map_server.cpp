#include "io/map_server.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "io/atomic_file.h"
#include "io/image_file.h"

namespace manifold::io {
namespace {

std::uint8_t TrinaryValue(grid::CellState s) {
  switch (s) {
    case grid::CellState::kOccupied:
      return 0;
    case grid::CellState::kFree:
      return 254;
    case grid::CellState::kUnknown:
      break;
  }
  return 205;
}

Result<MapServerMetadata> ParseMetadata(const std::string& text, const std::string& where) {
  MapServerMetadata m;
  try {
    const YAML::Node root = YAML::Load(text);
    if (!root.IsMap()) return Error{"not a YAML map", where};
    for (const char* key : {"image", "resolution", "origin"}) {
      if (!root[key]) return Error{std::string("missing key '") + key + "'", where};
    }
    m.image = root["image"].as<std::string>();
    m.resolution_m = root["resolution"].as<double>();
    const YAML::Node origin = root["origin"];
    if (!origin.IsSequence() || origin.size() < 2 || origin.size() > 3) {
      return Error{"origin must be [x, y] or [x, y, yaw]", where + ": key origin"};
    }
    m.origin_world = {origin[0].as<double>(), origin[1].as<double>()};
    if (origin.size() == 3) m.origin_yaw_rad = origin[2].as<double>();
    if (root["negate"]) m.negate = root["negate"].as<int>() != 0;
    if (root["occupied_thresh"]) m.occupied_thresh = root["occupied_thresh"].as<double>();
    if (root["free_thresh"]) m.free_thresh = root["free_thresh"].as<double>();
    if (root["mode"] && root["mode"].as<std::string>() != "trinary") {
      return Error{"only mode 'trinary' is supported, got '" + root["mode"].as<std::string>() + "'",
                   where + ": key mode"};
    }
  } catch (const YAML::Exception& e) {
    return Error{std::string("bad YAML: ") + e.what(), where};
  }
  if (!(m.resolution_m > 0.0)) return Error{"resolution must be > 0", where + ": key resolution"};
  if (!(m.free_thresh >= 0.0 && m.free_thresh < m.occupied_thresh && m.occupied_thresh <= 1.0)) {
    return Error{"need 0 <= free_thresh < occupied_thresh <= 1", where};
  }
  return m;
}

grid::OccupancyGrid ToGrid(const cv::Mat& image, const MapServerMetadata& m,
                           grid::GridOptions options) {
  options.resolution_m = m.resolution_m;
  grid::OccupancyGrid grid(options, m.origin_world, image.cols, image.rows);
  for (int r = 0; r < image.rows; ++r) {
    const auto* row = image.ptr<std::uint8_t>(r);
    for (int c = 0; c < image.cols; ++c) {
      const double v = row[c];
      const double p = m.negate ? v / 255.0 : (255.0 - v) / 255.0;
      const grid::CellIndex cell{c, image.rows - 1 - r};
      if (p > m.occupied_thresh) {
        grid.SetLogOdds(cell, options.clamp_max);
      } else if (p < m.free_thresh) {
        grid.SetLogOdds(cell, options.clamp_min);
      }
    }
  }
  return grid;
}

}  // namespace

std::string FormatMapServerYaml(const std::string& image_name, const grid::OccupancyGrid& grid) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer,
                "image: %s\nresolution: %f\norigin: [%f, %f, %f]\nnegate: 0\n"
                "occupied_thresh: 0.65\nfree_thresh: 0.196\n\n",
                image_name.c_str(), grid.resolution_m(), grid.origin().x, grid.origin().y, 0.0);
  return buffer;
}

std::string EncodeTrinaryPgm(const grid::OccupancyGrid& grid) {
  char header[128];
  std::snprintf(header, sizeof header, "P5\n# CREATOR: map_saver.cpp %.3f m/pix\n%d %d\n255\n",
                grid.resolution_m(), grid.width(), grid.height());
  std::string out(header);
  out.reserve(out.size() + static_cast<std::size_t>(grid.width()) * grid.height());
  for (int y = grid.height() - 1; y >= 0; --y) {  // top row first
    for (int x = 0; x < grid.width(); ++x) {
      out.push_back(static_cast<char>(TrinaryValue(grid.State({x, y}))));
    }
  }
  return out;
}

Status WriteMapServer(const grid::OccupancyGrid& grid, const std::string& basename) {
  const std::string pgm_path = basename + ".pgm";
  const std::string image_name = std::filesystem::path(pgm_path).filename().string();
  if (Status s = WriteFileAtomically(pgm_path, EncodeTrinaryPgm(grid)); !s.ok()) return s;
  return WriteFileAtomically(basename + ".yaml", FormatMapServerYaml(image_name, grid));
}

Result<MapServerMap> ReadMapServer(const std::string& yaml_path, const grid::GridOptions& options) {
  Result<std::string> text = ReadFile(yaml_path, kMaxYamlFileBytes);
  if (!text.ok()) return text.error();
  Result<MapServerMetadata> meta = ParseMetadata(*text, yaml_path);
  if (!meta.ok()) return meta.error();
  std::filesystem::path image_path(meta->image);
  if (image_path.is_relative()) {
    image_path = std::filesystem::path(yaml_path).parent_path() / image_path;
  }
  cv::Mat image;
  const std::size_t max_pixels = std::min(kMaxImagePixels, options.max_cells);
  if (Status st = ReadGrayImage(image_path.string(), &image, max_pixels); !st) {
    return st.error().In(yaml_path + ": key image");
  }
  return MapServerMap{*meta, ToGrid(image, *meta, options)};
}

}  // namespace manifold::io

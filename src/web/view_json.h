// The JSON the page reads (one text WebSocket message per view, per scan) and the binary map
// message. Pure functions: the server calls them on its own encoder thread, tests call them
// directly. Positions go out in centimetres of precision, angles in milliradians; trails are
// thinned and closures capped, so a view of 32 robots stays a few tens of kilobytes.
//
// Messages (all objects carry "type"):
//   view: {"type":"view","seq":N,"title","mode","clock_s","time_left_s","speed","ended",
//          "map":{"revision":R}|null,"robots":[{"name","state","detail","pose":[x,y,yaw]|null,
//          "trail":[x0,y0,x1,y1,...],"goal":[x,y]|null,"lag_s","queue","scan_age_s","nodes",
//          "distance_m","dropped","component","has_scan"}],"landmarks":[{"type":"rfid"|"victim",
//          "id","label","p":[x,y]}],"frontiers":[{"p":[x,y],"size_m"}],"closures":[{"a":[x,y],
//          "b":[x,y],"kind"}],"closures_total":N,"components":[{"robots":[...],"nodes"}]}
//   scan: {"type":"scan","seq":N,"robot","pose":[x,y,yaw],"points":[x0,y0,...]} (world frame)
//   map (binary): u32 little-endian length L, L bytes of {"type":"map","revision","width",
//          "height","resolution_m","origin":[x,y]}, then the PNG (png.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/se2.h"
#include "web/map_image.h"
#include "web/view.h"

namespace manifold::web {

struct EncodeOptions {
  std::size_t max_trail_points = 400;  // per robot, after thinning
  double min_trail_spacing_m = 0.1;    // consecutive trail points at least this far apart
  std::size_t max_closures = 500;      // the newest are kept
  std::size_t max_frontiers = 300;
  std::size_t max_scan_points = 1081;
};

// The trail with points closer than min_spacing_m to the last kept one dropped (the newest point
// always kept), then evenly subsampled to at most max_points (first and last kept).
std::vector<geometry::Point2> ThinTrail(const std::vector<geometry::Point2>& trail,
                                        double min_spacing_m, std::size_t max_points);

std::string EncodeView(const View& view, std::uint64_t sequence, const EncodeOptions& options);

// The robot's latest scan as world points ("" when it has no scan or no pose).
std::string EncodeScan(const RobotView& robot, std::uint64_t sequence,
                       const EncodeOptions& options);

// The binary map message around an already encoded PNG of `image`.
std::string EncodeMapFrame(const MapImage& image, const std::string& png);

}  // namespace manifold::web

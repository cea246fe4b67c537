#include "mapping/annotated_map.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "mapping/cleared_area.h"
#include "mapping/jury_layer.h"
#include "mapping/label_placement.h"
#include "mapping/map_legend.h"

namespace manifold::mapping {
namespace {

using geometry::Point2;

constexpr int kLeft = 64;    // y-axis labels
constexpr int kTop = 58;     // title, two lines
constexpr int kBottom = 44;  // x-axis labels
constexpr int kPanel = 250;  // legend, north arrow, scale bar

cv::Scalar Bgr(Rgb c) {
  return {static_cast<double>(c.b), static_cast<double>(c.g), static_cast<double>(c.r)};
}

// Distinct from each other and from the blue, yellow, red and orange markers.
constexpr std::array<Rgb, 8> kPaths = {{{123, 63, 160},   // purple
                                        {0, 150, 140},    // teal
                                        {140, 90, 30},    // brown
                                        {224, 90, 160},   // pink
                                        {80, 96, 112},    // slate
                                        {122, 138, 0},    // olive
                                        {128, 0, 48},     // maroon
                                        {0, 112, 140}}};  // petrol

// The pixel holding a continuous pixel position (OpenCV draws centred on whole pixels).
cv::Point ToCv(Point2 p) {
  return {static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y))};
}

// The jury layer's pure colours turned into the annotated map's softer ones.
void Recolour(cv::Mat& img) {
  for (int r = 0; r < img.rows; ++r) {
    auto* row = img.ptr<cv::Vec3b>(r);
    for (int c = 0; c < img.cols; ++c) {
      cv::Vec3b& px = row[c];
      if (px == cv::Vec3b(255, 0, 0))
        px = cv::Vec3b(kAnnotatedUnknown.b, kAnnotatedUnknown.g, kAnnotatedUnknown.r);
      if (px == cv::Vec3b(0, 255, 0))
        px = cv::Vec3b(kAnnotatedCleared.b, kAnnotatedCleared.g, kAnnotatedCleared.r);
    }
  }
}

// Faint lines every spacing_m over free and cleared space only (walls stay crisp).
void DrawGrid(cv::Mat& map, const RasterFrame& f, double spacing_m) {
  if (spacing_m <= 0.0) return;
  const cv::Vec3b line(235, 215, 190);
  const cv::Vec3b white(255, 255, 255);
  const cv::Vec3b cleared(kAnnotatedCleared.b, kAnnotatedCleared.g, kAnnotatedCleared.r);
  const auto tint = [&](int r, int c) {
    cv::Vec3b& px = map.at<cv::Vec3b>(r, c);
    if (px == white)
      px = line;
    else if (px == cleared)
      px = cv::Vec3b(200, 215, 170);
  };
  const double x_max = f.top_left_world.x + f.width_px * f.pixel_size_m;
  const double y_min = f.top_left_world.y - f.height_px * f.pixel_size_m;
  for (double x = std::ceil(f.top_left_world.x / spacing_m) * spacing_m; x < x_max;
       x += spacing_m) {
    const int c = static_cast<int>(std::floor(f.ToPixel({x, 0.0}).x));
    if (c < 0 || c >= map.cols) continue;
    for (int r = 0; r < map.rows; ++r) tint(r, c);
  }
  for (double y = std::ceil(y_min / spacing_m) * spacing_m; y < f.top_left_world.y;
       y += spacing_m) {
    const int r = static_cast<int>(std::floor(f.ToPixel({0.0, y}).y));
    if (r < 0 || r >= map.rows) continue;
    for (int c = 0; c < map.cols; ++c) tint(r, c);
  }
}

void DrawPaths(cv::Mat& map, const RasterFrame& f, const std::vector<RobotPath>& paths) {
  for (std::size_t i = 0; i < paths.size(); ++i) {
    std::vector<cv::Point> pts;
    for (const PathPose& p : paths[i].poses)
      pts.push_back(ToCv(f.ToPixel(p.world_T_robot.translation())));
    if (pts.size() >= 2) cv::polylines(map, pts, false, Bgr(PathColourOf(i)), 2, cv::LINE_AA);
  }
  for (std::size_t i = 0; i < paths.size(); ++i) {  // markers over every path
    if (paths[i].poses.empty()) continue;
    const cv::Point start = ToCv(f.ToPixel(paths[i].poses.front().world_T_robot.translation()));
    const cv::Point end = ToCv(f.ToPixel(paths[i].poses.back().world_T_robot.translation()));
    DrawStartMarker(map, start);
    DrawEndMarker(map, end);
  }
}

void DrawTagMarkers(cv::Mat& map, const RasterFrame& f, const std::vector<TagEstimate>& tags) {
  for (const TagEstimate& t : tags) {
    DrawTagMarker(map, ToCv(f.ToPixel(t.world_p)), !t.dropped_by.empty());
  }
}

void DrawVictimMarkers(cv::Mat& map, const RasterFrame& f,
                       const std::vector<VictimEstimate>& victims) {
  for (const VictimEstimate& v : victims) DrawVictimMarker(map, ToCv(f.ToPixel(v.world_p)));
}

struct MapLabel {
  std::string text;
  cv::Point anchor;
  Rgb colour;
  double scale;
  int thickness;
  int marker_half_px;  // how far its marker reaches (map_legend's markers, halo included)
};

// Victim numbers first (they matter most to a judge), then robot names at their paths' ends,
// then tag ids: the order PlaceLabels gives places in.
std::vector<MapLabel> Labels(const RasterFrame& f, const ReportInput& input) {
  std::vector<MapLabel> labels;
  for (const VictimEstimate& v : input.victims) {
    labels.push_back({std::to_string(v.id), ToCv(f.ToPixel(v.world_p)), kVictimRed, 0.6, 2, 12});
  }
  for (std::size_t i = 0; i < input.paths.size(); ++i) {
    if (input.paths[i].poses.empty()) continue;
    const Point2 end = input.paths[i].poses.back().world_T_robot.translation();
    labels.push_back({input.paths[i].name, ToCv(f.ToPixel(end)), PathColourOf(i), 0.5, 1, 8});
  }
  for (const TagEstimate& t : input.tags) {
    labels.push_back({std::to_string(t.id), ToCv(f.ToPixel(t.world_p)), {60, 60, 60}, 0.38, 1, 7});
  }
  return labels;
}

// Every label where it covers no other label and no marker if it can (mapping/label_placement),
// drawn in reverse order so that a victim's number is drawn last, over anything.
void DrawLabels(cv::Mat& map, const RasterFrame& f, const ReportInput& input) {
  const std::vector<MapLabel> labels = Labels(f, input);
  std::vector<LabelRequest> requests;
  std::vector<int> ascent;
  for (const MapLabel& l : labels) {
    int base = 0;
    const cv::Size size =
        cv::getTextSize(l.text, cv::FONT_HERSHEY_SIMPLEX, l.scale, l.thickness, &base);
    requests.push_back({l.anchor.x, l.anchor.y, size.width, size.height + base, l.marker_half_px});
    ascent.push_back(size.height);
  }
  const std::vector<PixelBox> boxes = PlaceLabels(requests, map.cols, map.rows);
  for (std::size_t k = labels.size(); k-- > 0;) {
    const MapLabel& l = labels[k];
    DrawLabel(map, l.text, {boxes[k].x, boxes[k].y + ascent[k]}, l.colour, l.scale, l.thickness);
  }
}

// A step between labelled ticks: the smallest of 1, 2, 5, 10, 20, 50 m at least min_px apart.
double LabelStep(double pixels_per_m, double min_px) {
  for (double s : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0}) {
    if (s * pixels_per_m >= min_px) return s;
  }
  return 100.0;
}

// Ticks every metre and labels along the map's left and bottom edges, in world metres.
void DrawAxes(cv::Mat& img, const RasterFrame& map_frame, cv::Point at) {
  const double ppm = 1.0 / map_frame.pixel_size_m;
  const cv::Rect box(at.x, at.y, map_frame.width_px, map_frame.height_px);
  cv::rectangle(img, box, cv::Scalar(0, 0, 0), 1);
  const double step = LabelStep(ppm, 48.0);
  const double x0 = map_frame.top_left_world.x;
  const double y_top = map_frame.top_left_world.y;
  char buf[32];
  for (double x = std::ceil(x0); x <= x0 + map_frame.width_px / ppm; x += 1.0) {
    const int c = at.x + static_cast<int>(std::lround((x - x0) * ppm));
    const bool major = std::fmod(std::abs(x), step) < 1e-9;
    cv::line(img, {c, box.br().y}, {c, box.br().y + (major ? 7 : 3)}, cv::Scalar(0, 0, 0), 1);
    if (!major) continue;
    std::snprintf(buf, sizeof buf, "%.0f", x + 0.0);  // + 0.0: no "-0"
    DrawCentredText(img, buf, {c, box.br().y + 22}, 0.42);
  }
  for (double y = std::ceil(y_top - map_frame.height_px / ppm); y <= y_top; y += 1.0) {
    const int r = at.y + static_cast<int>(std::lround((y_top - y) * ppm));
    const bool major = std::fmod(std::abs(y), step) < 1e-9;
    cv::line(img, {at.x - (major ? 7 : 3), r}, {at.x, r}, cv::Scalar(0, 0, 0), 1);
    if (!major) continue;
    std::snprintf(buf, sizeof buf, "%.0f", y + 0.0);
    DrawRightAlignedText(img, buf, {at.x - 10, r + 5}, 0.42);
  }
  DrawCentredText(img, "x [m] (east)", {at.x + box.width / 2, box.br().y + 40}, 0.45);
  DrawRightAlignedText(img, "y [m]", {at.x - 10, at.y - 8}, 0.45);
}

// Text in which each "^2" is drawn as a raised, smaller 2 (Hershey fonts have no "²").
void DrawLabelWithSquares(cv::Mat& img, const std::string& text, cv::Point at, Rgb colour,
                          double scale) {
  std::size_t from = 0;
  while (from <= text.size()) {
    const std::size_t hat = text.find("^2", from);
    const std::string piece = text.substr(from, hat == std::string::npos ? hat : hat - from);
    int base = 0;
    const cv::Size size = cv::getTextSize(piece, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &base);
    DrawLabel(img, piece, at, colour, scale);
    at.x += size.width;
    if (hat == std::string::npos) break;
    const double small = scale * 0.65;
    const cv::Size two = cv::getTextSize("2", cv::FONT_HERSHEY_SIMPLEX, small, 1, &base);
    DrawLabel(img, "2", {at.x + 1, at.y - size.height / 2}, colour, small);
    at.x += two.width + 2;
    from = hat + 2;
  }
}

std::string TitleLine(const MissionInfo& info) {
  std::string t = info.team.empty() ? "manifold" : info.team;
  if (!info.mission.empty()) t += "  |  " + info.mission;
  char buf[64];
  std::snprintf(buf, sizeof buf, "  |  mission time %.0f s", info.mission_time_s);
  t += buf;
  if (!info.date_time.empty()) t += "  |  " + info.date_time;
  return t;
}

std::string CountsLine(const grid::OccupancyGrid& grid, std::span<const std::uint8_t> cleared,
                       const ReportInput& input) {
  std::size_t cleared_cells = 0;
  for (std::uint8_t c : cleared) cleared_cells += c != 0;
  const double cell_m2 = grid.resolution_m() * grid.resolution_m();
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "%zu robots   %zu victims   %zu RFID tags   explored %.0f m^2   cleared %.0f m^2",
                input.paths.size(), input.victims.size(), input.tags.size(), FreeArea(grid),
                static_cast<double>(cleared_cells) * cell_m2);
  return buf;
}

}  // namespace

Rgb PathColourOf(std::size_t i) { return kPaths[i % kPaths.size()]; }

RasterFrame RenderAnnotatedMap(const grid::OccupancyGrid& grid,
                               std::span<const std::uint8_t> cleared, const ReportInput& input,
                               cv::Mat& out, const AnnotatedMapOptions& options) {
  const RasterFrame map_frame = FrameOverGrid(grid, options.pixels_per_m);
  std::vector<std::string> names;
  for (const RobotPath& p : input.paths) names.push_back(p.name);
  const int panel_rows = LegendHeight(names.size());
  const int map_rows = std::max(map_frame.height_px, panel_rows);
  const RasterFrame frame =
      map_frame.Padded(kLeft, kTop, kPanel, kBottom + map_rows - map_frame.height_px);
  out.create(frame.height_px, frame.width_px, CV_8UC3);
  out.setTo(cv::Scalar(255, 255, 255));
  if (map_frame.width_px > 0 && map_frame.height_px > 0) {
    cv::Mat map = out(cv::Rect(kLeft, kTop, map_frame.width_px, map_frame.height_px));
    RenderJuryLayer(grid, cleared, map_frame).copyTo(map);
    Recolour(map);
    DrawGrid(map, map_frame, options.grid_spacing_m);
    DrawPaths(map, map_frame, input.paths);
    DrawTagMarkers(map, map_frame, input.tags);
    DrawLabels(map, map_frame, input);
    DrawVictimMarkers(map, map_frame, input.victims);  // last: nothing hides a victim
  }
  DrawAxes(out, map_frame, {kLeft, kTop});
  DrawLabel(out, TitleLine(input.info), {kLeft, 24}, {0, 0, 0}, 0.62, 2);
  DrawLabelWithSquares(out, CountsLine(grid, cleared, input), {kLeft, 46}, {60, 60, 60}, 0.45);
  DrawLegend(out, {kLeft + map_frame.width_px + 24, kTop}, names, options.pixels_per_m,
             kPanel - 40);
  return frame;
}

}  // namespace manifold::mapping

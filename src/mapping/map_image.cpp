#include "mapping/map_image.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace manifold::mapping {
namespace {

const cv::Vec3b kFreeBgr(255, 255, 255);
const cv::Vec3b kUnknownBgr(190, 190, 190);
const cv::Vec3b kWallBgr(0, 0, 0);
const cv::Vec3b kGridLineBgr(238, 224, 205);  // light blue-grey, only drawn over free space
const cv::Scalar kRfidBgr(0, 160, 255);       // orange
const cv::Scalar kVictimBgr(0, 0, 230);       // red
const cv::Scalar kTextBgr(20, 20, 20);
constexpr int kFooterRows = 24;  // white strip under the map for the scale bar and title

// Trajectory colours, one per robot in order (Okabe-Ito palette, colour-blind safe), BGR.
const std::array<cv::Scalar, 7> kPalette = {cv::Scalar(178, 114, 0),  cv::Scalar(0, 94, 213),
                                            cv::Scalar(115, 158, 0),  cv::Scalar(167, 121, 204),
                                            cv::Scalar(233, 180, 86), cv::Scalar(0, 159, 230),
                                            cv::Scalar(66, 228, 240)};

cv::Point ToCv(geometry::Point2 p) {
  return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))};
}

// Text with a white halo so it stays legible over walls and paths.
void Label(cv::Mat& img, const std::string& text, cv::Point at, const cv::Scalar& colour) {
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  cv::putText(img, text, at, font, 0.4, cv::Scalar(255, 255, 255), 3, cv::LINE_AA);
  cv::putText(img, text, at, font, 0.4, colour, 1, cv::LINE_AA);
}

cv::Mat CellColours(const grid::OccupancyGrid& grid) {
  cv::Mat img(grid.height(), grid.width(), CV_8UC3);
  for (int r = 0; r < grid.height(); ++r) {
    auto* row = img.ptr<cv::Vec3b>(r);
    for (int c = 0; c < grid.width(); ++c) {
      switch (grid.State({c, grid.height() - 1 - r})) {
        case grid::CellState::kOccupied:
          row[c] = kWallBgr;
          break;
        case grid::CellState::kFree:
          row[c] = kFreeBgr;
          break;
        case grid::CellState::kUnknown:
          row[c] = kUnknownBgr;
          break;
      }
    }
  }
  return img;
}

void DrawGridLines(cv::Mat& img, const grid::OccupancyGrid& grid, double spacing_m, int s) {
  if (spacing_m <= 0.0) return;
  const grid::Bounds b = grid.WorldBounds();
  const auto tint = [&](int x, int y) {
    auto& px = img.at<cv::Vec3b>(y, x);
    if (px == kFreeBgr) px = kGridLineBgr;
  };
  for (double wx = std::ceil(b.min.x / spacing_m) * spacing_m; wx < b.max.x; wx += spacing_m) {
    const int x = ToCv(WorldToPixel(grid, {wx, 0.0}, s)).x;
    if (x < 0 || x >= img.cols) continue;
    for (int y = 0; y < img.rows; ++y) tint(x, y);
  }
  for (double wy = std::ceil(b.min.y / spacing_m) * spacing_m; wy < b.max.y; wy += spacing_m) {
    const int y = ToCv(WorldToPixel(grid, {0.0, wy}, s)).y;
    if (y < 0 || y >= img.rows) continue;
    for (int x = 0; x < img.cols; ++x) tint(x, y);
  }
}

void DrawTrajectories(cv::Mat& img, const grid::OccupancyGrid& grid,
                      const std::vector<Trajectory>& trajectories, int s) {
  for (std::size_t i = 0; i < trajectories.size(); ++i) {
    const Trajectory& t = trajectories[i];
    if (t.points_world.empty()) continue;
    const cv::Scalar colour = kPalette[i % kPalette.size()];
    std::vector<cv::Point> pts;
    pts.reserve(t.points_world.size());
    for (const auto& p : t.points_world) pts.push_back(ToCv(WorldToPixel(grid, p, s)));
    cv::polylines(img, pts, false, colour, 2, cv::LINE_AA);
    cv::circle(img, pts.front(), 4, colour, cv::FILLED, cv::LINE_AA);  // start
    if (!t.label.empty()) Label(img, t.label, pts.back() + cv::Point(5, -5), colour);
  }
}

void DrawLandmarks(cv::Mat& img, const grid::OccupancyGrid& grid,
                   const std::vector<Landmark>& landmarks, int s) {
  for (const Landmark& l : landmarks) {
    const cv::Point p = ToCv(WorldToPixel(grid, l.position_world, s));
    if (l.kind == LandmarkKind::kRfidTag) {
      const cv::Rect box(p.x - 3, p.y - 3, 7, 7);
      cv::rectangle(img, box, kRfidBgr, cv::FILLED);
      cv::rectangle(img, box, kTextBgr, 1);
      if (!l.label.empty()) Label(img, l.label, p + cv::Point(6, 12), kTextBgr);
    } else {
      cv::circle(img, p, 6, kVictimBgr, cv::FILLED, cv::LINE_AA);
      cv::circle(img, p, 6, kTextBgr, 1, cv::LINE_AA);
      if (!l.label.empty()) Label(img, l.label, p + cv::Point(9, -6), kVictimBgr);
    }
  }
}

// The footer under the map: a bar of a round length (1, 2, 5, 10, 20 or 50 m) no longer than
// a quarter of the picture, in alternating segments, then the title.
void DrawFooter(cv::Mat& img, int map_rows, double pixels_per_m, bool scale_bar,
                const std::string& title) {
  img.rowRange(map_rows, img.rows).setTo(cv::Scalar(255, 255, 255));
  const int base = img.rows - 8;
  int x = 10;
  if (scale_bar) {
    double length_m = 1.0;
    for (double l : {2.0, 5.0, 10.0, 20.0, 50.0}) {
      if (l * pixels_per_m <= img.cols / 4.0) length_m = l;
    }
    const int segments = length_m <= 10.0 ? static_cast<int>(length_m) : 5;
    const int bar_px = static_cast<int>(std::lround(length_m * pixels_per_m));
    for (int k = 0; k < segments; ++k) {
      const int x0 = x + k * bar_px / segments;
      const int x1 = x + (k + 1) * bar_px / segments;
      cv::rectangle(img, cv::Rect(x0, base - 6, std::max(1, x1 - x0), 6), kTextBgr,
                    k % 2 == 0 ? cv::FILLED : 1);
    }
    x += bar_px + 6;
    const std::string text = std::to_string(static_cast<int>(length_m)) + " m";
    Label(img, text, cv::Point(x, base), kTextBgr);
    x += 40;
  }
  if (!title.empty()) Label(img, title, cv::Point(x, base), kTextBgr);
}

}  // namespace

geometry::Point2 WorldToPixel(const grid::OccupancyGrid& grid, geometry::Point2 p,
                              int pixels_per_cell) {
  const geometry::Point2 g = grid.WorldToGrid(p);
  return {g.x * pixels_per_cell, (grid.height() - g.y) * pixels_per_cell};
}

cv::Mat ToTrinaryImage(const grid::OccupancyGrid& grid) {
  cv::Mat img(grid.height(), grid.width(), CV_8UC1);
  for (int r = 0; r < grid.height(); ++r) {
    auto* row = img.ptr<std::uint8_t>(r);
    for (int c = 0; c < grid.width(); ++c) {
      switch (grid.State({c, grid.height() - 1 - r})) {
        case grid::CellState::kOccupied:
          row[c] = kTrinaryOccupied;
          break;
        case grid::CellState::kFree:
          row[c] = kTrinaryFree;
          break;
        case grid::CellState::kUnknown:
          row[c] = kTrinaryUnknown;
          break;
      }
    }
  }
  return img;
}

cv::Mat RenderAnnotated(const grid::OccupancyGrid& grid, const Annotations& annotations,
                        const RenderStyle& style) {
  const int s = std::max(1, style.pixels_per_cell);
  if (grid.empty()) return cv::Mat(s, s, CV_8UC3, cv::Scalar(190, 190, 190));
  const int map_rows = grid.height() * s;
  cv::Mat img(map_rows + kFooterRows, grid.width() * s, CV_8UC3);
  cv::Mat map = img.rowRange(0, map_rows);
  cv::resize(CellColours(grid), map, map.size(), 0, 0, cv::INTER_NEAREST);
  DrawGridLines(img, grid, style.grid_spacing_m, s);
  DrawTrajectories(img, grid, annotations.trajectories, s);
  DrawLandmarks(img, grid, annotations.landmarks, s);
  DrawFooter(img, map_rows, s / grid.resolution_m(), style.scale_bar, annotations.title);
  return img;
}

}  // namespace manifold::mapping

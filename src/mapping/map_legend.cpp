#include "mapping/map_legend.h"

#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "mapping/annotated_map.h"
#include "mapping/jury_layer.h"

namespace manifold::mapping {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr int kRow = 22;         // legend row height
constexpr int kNorthBlock = 96;  // north arrow
constexpr int kScaleBlock = 64;  // scale bar
constexpr int kNotesBlock = 48;  // two lines of notes
const cv::Scalar kBlack(0, 0, 0);

cv::Scalar Bgr(Rgb c) {
  return {static_cast<double>(c.b), static_cast<double>(c.g), static_cast<double>(c.r)};
}

void Swatch(cv::Mat& img, cv::Point at, Rgb colour) {
  const cv::Rect box(at.x, at.y - 12, 26, 14);
  cv::rectangle(img, box, Bgr(colour), cv::FILLED);
  cv::rectangle(img, box, kBlack, 1);
}

void NorthArrow(cv::Mat& img, cv::Point top_centre) {
  const cv::Point tip = top_centre + cv::Point(0, 26);
  const cv::Point base = tip + cv::Point(0, 56);
  cv::arrowedLine(img, base, tip, kBlack, 3, cv::LINE_AA, 0, 0.3);
  DrawCentredText(img, "N", top_centre + cv::Point(0, 18), 0.7);
  DrawLabel(img, "world +y = north", base + cv::Point(16, -22), {0, 0, 0}, 0.42);
  DrawLabel(img, "world +x = east", base + cv::Point(16, -4), {0, 0, 0}, 0.42);
}

// A bar of the longest round length (1, 2, 5, 10, 20, 50 m) that fits in max_px, in
// alternating black and white metre segments (5 segments past 10 m).
void ScaleBar(cv::Mat& img, cv::Point at, double pixels_per_m, int max_px) {
  double length_m = 1.0;
  for (double l : {2.0, 5.0, 10.0, 20.0, 50.0}) {
    if (l * pixels_per_m <= max_px) length_m = l;
  }
  const int segments = length_m <= 10.0 ? static_cast<int>(length_m) : 5;
  const int y = at.y + 28;
  for (int k = 0; k < segments; ++k) {
    const int x0 = at.x + static_cast<int>(std::lround(k * length_m / segments * pixels_per_m));
    const int x1 =
        at.x + static_cast<int>(std::lround((k + 1) * length_m / segments * pixels_per_m));
    const cv::Rect seg(x0, y, x1 - x0, 8);
    if (k % 2 == 0) cv::rectangle(img, seg, kBlack, cv::FILLED);
    cv::rectangle(img, seg, kBlack, 1);
  }
  const int end_x = at.x + static_cast<int>(std::lround(length_m * pixels_per_m));
  DrawCentredText(img, "0", {at.x, y + 26}, 0.42);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f m", length_m);
  DrawCentredText(img, buf, {end_x, y + 26}, 0.42);
  DrawLabel(img, "Scale", {at.x, at.y + 14}, {0, 0, 0}, 0.5, 1);
}

}  // namespace

void DrawLabel(cv::Mat& img, const std::string& text, cv::Point at, Rgb colour, double scale,
               int thickness) {
  cv::putText(img, text, at, kFont, scale, cv::Scalar(255, 255, 255), thickness + 3, cv::LINE_AA);
  cv::putText(img, text, at, kFont, scale, Bgr(colour), thickness, cv::LINE_AA);
}

void DrawCentredText(cv::Mat& img, const std::string& text, cv::Point c, double scale) {
  int base = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, 1, &base);
  DrawLabel(img, text, {c.x - size.width / 2, c.y}, {0, 0, 0}, scale);
}

void DrawRightAlignedText(cv::Mat& img, const std::string& text, cv::Point r, double scale) {
  int base = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, 1, &base);
  DrawLabel(img, text, {r.x - size.width, r.y}, {0, 0, 0}, scale);
}

void DrawStartMarker(cv::Mat& img, cv::Point at) {
  cv::circle(img, at, 7, Bgr(kStartBlue), cv::FILLED, cv::LINE_AA);
  cv::circle(img, at, 7, kBlack, 1, cv::LINE_AA);
}

void DrawEndMarker(cv::Mat& img, cv::Point at) {
  cv::circle(img, at, 7, Bgr(kEndYellow), cv::FILLED, cv::LINE_AA);
  cv::circle(img, at, 7, kBlack, 1, cv::LINE_AA);
}

void DrawVictimMarker(cv::Mat& img, cv::Point at) {
  const cv::Point a(8, 8), b(8, -8);
  for (const auto& [colour, thick] :
       {std::pair{cv::Scalar(255, 255, 255), 7}, std::pair{Bgr(kVictimRed), 3}}) {
    cv::line(img, at - a, at + a, colour, thick, cv::LINE_AA);
    cv::line(img, at - b, at + b, colour, thick, cv::LINE_AA);
  }
}

void DrawTagMarker(cv::Mat& img, cv::Point at, bool dropped) {
  const std::vector<cv::Point> diamond = {at + cv::Point(0, -6), at + cv::Point(6, 0),
                                          at + cv::Point(0, 6), at + cv::Point(-6, 0)};
  if (dropped) {
    cv::polylines(img, diamond, true, Bgr(kTagOrange), 2, cv::LINE_AA);
  } else {
    cv::fillConvexPoly(img, diamond, Bgr(kTagOrange), cv::LINE_AA);
    cv::polylines(img, diamond, true, kBlack, 1, cv::LINE_AA);
  }
}

int LegendHeight(std::size_t robots) {
  return kRow * static_cast<int>(1 + 4 + robots + 5) + 12 + kNorthBlock + kScaleBlock + kNotesBlock;
}

void DrawLegend(cv::Mat& img, cv::Point at, const std::vector<std::string>& robot_names,
                double pixels_per_m, int width) {
  int y = at.y + 16;
  const int text_x = at.x + 36;
  const auto row = [&](const std::string& text) {
    DrawLabel(img, text, {text_x, y}, {0, 0, 0}, 0.45);
    y += kRow;
  };
  DrawLabel(img, "Legend", {at.x, y}, {0, 0, 0}, 0.55, 2);
  y += kRow;
  const std::pair<Rgb, const char*> cells[] = {{kJuryFree, "free"},
                                               {kAnnotatedUnknown, "unknown"},
                                               {kJuryOccupied, "obstacle"},
                                               {kAnnotatedCleared, "cleared (victim sensor)"}};
  for (const auto& [colour, text] : cells) {
    Swatch(img, {at.x, y}, colour);
    row(text);
  }
  for (std::size_t i = 0; i < robot_names.size(); ++i) {
    cv::line(img, {at.x, y - 5}, {at.x + 26, y - 5}, Bgr(PathColourOf(i)), 3, cv::LINE_AA);
    row("path of " + robot_names[i]);
  }
  DrawStartMarker(img, {at.x + 13, y - 5});
  row("start position");
  DrawEndMarker(img, {at.x + 13, y - 5});
  row("end position");
  DrawVictimMarker(img, {at.x + 13, y - 5});
  row("victim (report number)");
  DrawTagMarker(img, {at.x + 13, y - 5}, false);
  row("RFID tag found (id)");
  DrawTagMarker(img, {at.x + 13, y - 5}, true);
  row("RFID tag dropped (id)");
  y += 12;
  NorthArrow(img, {at.x + 20, y - 12});
  y += kNorthBlock;
  ScaleBar(img, {at.x, y - 16}, pixels_per_m, width - 20);
  y += kScaleBlock;
  char buf[96];
  std::snprintf(buf, sizeof buf, "grid 1 m, %.0f px/m", pixels_per_m);
  DrawLabel(img, buf, {at.x, y}, {60, 60, 60}, 0.42);
  DrawLabel(img, "axes: mission world frame, m", {at.x, y + 20}, {60, 60, 60}, 0.42);
}

}  // namespace manifold::mapping

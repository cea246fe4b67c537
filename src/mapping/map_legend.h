// The drawing vocabulary of the annotated map (annotated_map.h): its colours, the markers of
// starts, ends, victims and tags, labels with a white halo, and the side panel that explains
// them (legend, north arrow, scale bar). Kept apart so the legend is drawn with the very
// functions and colours the map uses, and so cannot disagree with it.
#pragma once

#include <cstddef>
#include <opencv2/core/types.hpp>
#include <string>
#include <vector>

#include "mapping/raster_frame.h"

namespace cv {
class Mat;
}

namespace manifold::mapping {

inline constexpr Rgb kAnnotatedUnknown{208, 208, 208};
inline constexpr Rgb kAnnotatedCleared{205, 236, 196};
inline constexpr Rgb kVictimRed{220, 0, 0};
inline constexpr Rgb kStartBlue{0, 70, 255};
inline constexpr Rgb kEndYellow{255, 215, 0};
inline constexpr Rgb kTagOrange{255, 140, 0};

// Text whose baseline starts at `at`, over a white halo; scale as cv::putText's.
void DrawLabel(cv::Mat& img, const std::string& text, cv::Point at, Rgb colour, double scale,
               int thickness = 1);
void DrawCentredText(cv::Mat& img, const std::string& text, cv::Point centre_baseline,
                     double scale);
void DrawRightAlignedText(cv::Mat& img, const std::string& text, cv::Point right_baseline,
                          double scale);

void DrawStartMarker(cv::Mat& img, cv::Point at);              // blue disc, black rim
void DrawEndMarker(cv::Mat& img, cv::Point at);                // yellow disc, black rim
void DrawVictimMarker(cv::Mat& img, cv::Point at);             // red cross on a white halo
void DrawTagMarker(cv::Mat& img, cv::Point at, bool dropped);  // orange diamond, hollow if dropped

// Height in pixels of the panel for `robots` paths.
int LegendHeight(std::size_t robots);

// The panel with its top-left corner at `at`, `width` pixels wide: the legend (map colours,
// each robot's path colour by name, the markers), a north arrow and a scale bar of a round
// length for pixels_per_m.
void DrawLegend(cv::Mat& img, cv::Point at, const std::vector<std::string>& robot_names,
                double pixels_per_m, int width);

}  // namespace manifold::mapping

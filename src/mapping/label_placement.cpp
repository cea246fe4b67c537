#include "mapping/label_placement.h"

#include <algorithm>
#include <array>
#include <limits>

namespace manifold::mapping {
namespace {

// The candidate boxes around an anchor, nearest-looking first: right, above, left, below, then
// the four corners.
std::array<PixelBox, 8> Candidates(const LabelRequest& l, int gap_px) {
  const int w = l.width, h = l.height, ax = l.anchor_x, ay = l.anchor_y;
  const int gap = l.marker_half_px + gap_px;
  return {{{ax + gap, ay - h / 2, w, h},
           {ax - w / 2, ay - gap - h, w, h},
           {ax - gap - w, ay - h / 2, w, h},
           {ax - w / 2, ay + gap, w, h},
           {ax + gap, ay - gap - h, w, h},
           {ax - gap - w, ay - gap - h, w, h},
           {ax + gap, ay + gap, w, h},
           {ax - gap - w, ay + gap, w, h}}};
}

// How much of the box lies outside the image.
int Outside(const PixelBox& b, int width, int height) {
  const PixelBox image{0, 0, width, height};
  return b.width * b.height - b.Overlap(image);
}

}  // namespace

int PixelBox::Overlap(const PixelBox& o) const {
  const int w = std::min(x + width, o.x + o.width) - std::max(x, o.x);
  const int h = std::min(y + height, o.y + o.height) - std::max(y, o.y);
  return w > 0 && h > 0 ? w * h : 0;
}

std::vector<PixelBox> PlaceLabels(const std::vector<LabelRequest>& labels, int image_width,
                                  int image_height, const LabelPlacementOptions& options) {
  std::vector<PixelBox> obstacles;
  for (const LabelRequest& l : labels) {
    const int m = l.marker_half_px;
    obstacles.push_back({l.anchor_x - m, l.anchor_y - m, 2 * m, 2 * m});
  }
  std::vector<PixelBox> placed;
  placed.reserve(labels.size());
  for (const LabelRequest& l : labels) {
    PixelBox best;
    long best_cost = std::numeric_limits<long>::max();
    for (const PixelBox& c : Candidates(l, options.gap_px)) {
      // Leaving the image is worse than covering another label, and both worse than a marker.
      long cost = 4L * Outside(c, image_width, image_height);
      for (const PixelBox& p : placed) cost += 2L * c.Overlap(p);
      for (const PixelBox& o : obstacles) cost += c.Overlap(o);
      if (cost < best_cost) {
        best_cost = cost;
        best = c;
      }
      if (cost == 0) break;
    }
    placed.push_back(best);
  }
  return placed;
}

}  // namespace manifold::mapping

// Where the annotated map's labels go so that they do not cover each other (issue 14: a robot's
// name was drawn over tag 19). Greedy, in the order given (the caller puts the labels that matter
// most first: victims, then robots, then tags): each label tries a fixed set of positions around
// its marker, nearest first, and takes the first that overlaps no label placed before it, no
// marker and stays inside the image; if none is free it takes the one with the least overlap. Pure
// integer geometry in pixels, no drawing.
#pragma once

#include <vector>

namespace manifold::mapping {

struct PixelBox {
  int x = 0, y = 0, width = 0, height = 0;  // top-left corner and size
  int Overlap(const PixelBox& o) const;     // shared area in pixels
};

struct LabelRequest {
  int anchor_x = 0, anchor_y = 0;  // the marker the label belongs to
  int width = 0, height = 0;       // the text's box (baseline included)
  int marker_half_px = 6;          // the marker's extent: a square this far around the anchor
};

struct LabelPlacementOptions {
  int gap_px = 1;  // between a marker's square and the nearest edge of its label
};

// The top-left corner of each label's box, in the order of `labels`; image_width/height bound it.
std::vector<PixelBox> PlaceLabels(const std::vector<LabelRequest>& labels, int image_width,
                                  int image_height, const LabelPlacementOptions& options = {});

}  // namespace manifold::mapping

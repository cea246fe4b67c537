// One published view as the viewers get it: its JSON encoded once, whatever the number of
// viewers, and the latest map message (PNG), encoded again only when the map's revision
// changes and downscaled to the pixel budget (walls kept). Pure; the server's encoder thread
// owns a FrameEncoder.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "web/view.h"
#include "web/view_json.h"

namespace manifold::web {

struct Frame {
  std::uint64_t sequence = 0;
  std::shared_ptr<const View> view;  // for the scans, encoded on demand
  std::shared_ptr<const std::string> view_message;
  std::uint64_t map_revision = 0;                  // 0: no map yet
  std::shared_ptr<const std::string> map_message;  // the latest map, maybe of an older view
};

struct FrameOptions {
  EncodeOptions encode;
  int max_map_side_px = 2048;
  int png_compression_level = 3;
};

class FrameEncoder {
 public:
  explicit FrameEncoder(FrameOptions options) : options_(options) {}

  // True when the view has a map whose revision is not the last one encoded.
  bool MapChanged(const View& view) const;
  // Encodes the view's map into the message the next frames carry.
  void EncodeMap(const View& view);
  // The next frame (sequence 1, 2, ...): the view's JSON and the latest map message.
  std::shared_ptr<const Frame> Encode(View view);

 private:
  FrameOptions options_;
  std::uint64_t sequence_ = 0;
  std::uint64_t map_revision_ = 0;
  bool has_map_ = false;
  std::shared_ptr<const std::string> map_message_;
};

}  // namespace manifold::web

#include "web/frame.h"

#include "web/png.h"

namespace manifold::web {

bool FrameEncoder::MapChanged(const View& view) const {
  return view.map && !view.map->empty() && (!has_map_ || view.map->revision != map_revision_);
}

void FrameEncoder::EncodeMap(const View& view) {
  if (!view.map || view.map->empty()) return;
  const int factor = DownscaleFactor(*view.map, options_.max_map_side_px);
  const MapImage scaled = factor > 1 ? Downscale(*view.map, factor) : MapImage{};
  const MapImage& image = factor > 1 ? scaled : *view.map;
  map_message_ = std::make_shared<const std::string>(
      EncodeMapFrame(image, EncodeMapPng(image, options_.png_compression_level)));
  map_revision_ = view.map->revision;
  has_map_ = true;
}

std::shared_ptr<const Frame> FrameEncoder::Encode(View view) {
  auto frame = std::make_shared<Frame>();
  frame->sequence = ++sequence_;
  frame->view_message =
      std::make_shared<const std::string>(EncodeView(view, frame->sequence, options_.encode));
  frame->map_revision = map_revision_;
  frame->map_message = map_message_;
  frame->view = std::make_shared<const View>(std::move(view));
  return frame;
}

}  // namespace manifold::web

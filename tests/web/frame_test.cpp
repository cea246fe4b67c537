#include "web/frame.h"

#include <gtest/gtest.h>

#include "web/json_reader.h"

namespace manifold::web {
namespace {

std::shared_ptr<const MapImage> Map(std::uint64_t revision, int width, int height) {
  auto map = std::make_shared<MapImage>();
  map->revision = revision;
  map->width = width;
  map->height = height;
  map->cells.assign(static_cast<std::size_t>(width) * height, kMapFree);
  for (int y = 0; y < height; ++y)
    map->cells[static_cast<std::size_t>(y) * width + width / 2] = kMapOccupied;
  return map;
}

View WithMap(std::shared_ptr<const MapImage> map) {
  View v;
  v.map = std::move(map);
  return v;
}

// The JSON header of a map message.
JsonValue Header(const std::string& message) {
  std::uint32_t n = 0;
  for (int k = 0; k < 4; ++k)
    n |= static_cast<std::uint32_t>(static_cast<unsigned char>(message[k])) << (8 * k);
  auto header = ParseJson(std::string_view(message).substr(4, n));
  EXPECT_TRUE(header.ok());
  return header.ok() ? *header : JsonValue();
}

TEST(Frame, SequencesCountUpAndTheViewIsKept) {
  FrameEncoder encoder({});
  for (std::uint64_t k = 1; k <= 3; ++k) {
    View v;
    v.clock_s = static_cast<double>(k);
    const auto frame = encoder.Encode(v);
    EXPECT_EQ(frame->sequence, k);
    auto json = ParseJson(*frame->view_message);
    ASSERT_TRUE(json.ok());
    EXPECT_NEAR(*json->Find("seq")->number(), static_cast<double>(k), 1e-9);
    EXPECT_NEAR(frame->view->clock_s, static_cast<double>(k), 1e-12);
    EXPECT_EQ(frame->map_message, nullptr);  // no map yet
  }
}

TEST(Frame, TheMapIsEncodedOncePerRevision) {
  FrameEncoder encoder({});
  const View first = WithMap(Map(0, 40, 30));  // revision 0 is a revision like any other
  ASSERT_TRUE(encoder.MapChanged(first));
  encoder.EncodeMap(first);
  const auto f1 = encoder.Encode(first);
  ASSERT_NE(f1->map_message, nullptr);
  EXPECT_FALSE(encoder.MapChanged(WithMap(Map(0, 40, 30))));
  const auto f2 = encoder.Encode(WithMap(Map(0, 40, 30)));
  EXPECT_EQ(f2->map_message, f1->map_message);  // the same bytes, shared
  EXPECT_FALSE(encoder.MapChanged(View{}));     // no map in the view: the old one stands
  EXPECT_EQ(encoder.Encode(View{})->map_message, f1->map_message);
  const View second = WithMap(Map(5, 40, 30));
  ASSERT_TRUE(encoder.MapChanged(second));
  encoder.EncodeMap(second);
  const auto f3 = encoder.Encode(second);
  EXPECT_EQ(f3->map_revision, 5u);
  EXPECT_NEAR(*Header(*f3->map_message).Find("revision")->number(), 5, 1e-9);
}

TEST(Frame, ALargeMapIsDownscaledToTheBudget) {
  FrameOptions options;
  options.max_map_side_px = 100;
  FrameEncoder encoder(options);
  const View v = WithMap(Map(1, 450, 120));  // factor 5: 90 x 24
  encoder.EncodeMap(v);
  const JsonValue header = Header(*encoder.Encode(v)->map_message);
  EXPECT_NEAR(*header.Find("width")->number(), 90, 1e-9);
  EXPECT_NEAR(*header.Find("height")->number(), 24, 1e-9);
  EXPECT_NEAR(*header.Find("resolution_m")->number(), 0.25, 1e-9);
}

}  // namespace
}  // namespace manifold::web

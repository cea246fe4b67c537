// libFuzzer target for the USARSim codec: bytes -> LineFramer (split at a position taken from
// the input) -> ParseLine (strict and lenient) -> Decode -> Encode -> Decode. Sanitizers catch
// memory and UB errors; the properties below abort on logic errors:
//   - the framer never hands out a line with CR/LF or longer than its bound;
//   - whatever decodes re-encodes to one CR LF terminated line that decodes again to the same
//     message type.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "usarsim/framer.h"
#include "usarsim/messages.h"
#include "usarsim/segments.h"

namespace {

using namespace manifold::usarsim;

void Check(bool ok) {
  if (!ok) std::abort();
}

void OnLine(const FramedLine& line, std::size_t max) {
  if (line.too_long) return;
  Check(line.text.size() <= max && line.text.find_first_of("\r\n") == std::string_view::npos);
  (void)ParseLine(line.text, ParseOptions{.allow_stray_text = true});
  auto m = Decode(line.text);
  if (!m) {
    Check(!m.error().what.empty());
    return;
  }
  (void)MessageName(*m);
  const std::string wire = Encode(*m);
  Check(wire.size() >= 2 && wire.compare(wire.size() - 2, 2, "\r\n") == 0);
  Check(wire.find_first_of("\r\n") == wire.size() - 2);
  if (wire.size() > kMaxLineBytes) return;  // a decoded 64 KiB line may grow when re-encoded
  auto again = Decode(wire);
  Check(again.ok() && again->index() == m->index());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  // A small bound too, so the too-long path is exercised by small inputs.
  for (std::size_t max : {kMaxLineBytes, std::size_t{64}}) {
    LineFramer framer(max);
    const std::size_t cut = size == 0 ? 0 : data[0] % (size + 1);
    auto sink = [max](const FramedLine& l) { OnLine(l, max); };
    framer.Feed(bytes.substr(0, cut), sink);
    framer.Feed(bytes.substr(cut), sink);
    framer.Finish(sink);
    Check(framer.buffer_capacity() <= max);
  }
  return 0;
}

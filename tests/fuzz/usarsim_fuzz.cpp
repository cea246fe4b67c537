// libFuzzer target for the USARSim codec: bytes -> LineFramer (split at a position taken from
// the input) -> ParseLine (strict and lenient) -> Decode -> Encode in both dialects
// (usarsim/dialect.h: the default layout and each dialect's ServerFormat) -> Decode, with a
// DialectDetector fed every line and the laser conversion of every RangeScanner reading.
// Sanitizers catch memory and UB errors; the properties below abort on logic errors:
//   - the framer never hands out a line with CR/LF or longer than its bound;
//   - whatever decodes re-encodes, in every layout, to one CR LF terminated line that decodes
//     again to the same message type;
//   - a laser reading whose ranges agree with its FOV/Resolution still does after re-encoding
//     (the digits AngleDecimals picks), unless its angles need more than 9 digits;
//   - the detector decides at most once and only counts conflicts afterwards.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "usarsim/dialect.h"
#include "usarsim/framer.h"
#include "usarsim/laser.h"
#include "usarsim/messages.h"
#include "usarsim/numbers.h"
#include "usarsim/segments.h"

namespace {

using namespace manifold::usarsim;

void Check(bool ok) {
  if (!ok) std::abort();
}

// One encoding of a decoded message: a single CR LF line that decodes to the same type.
void CheckEncoding(const Message& m, const EncodeOptions& options) {
  const std::string wire = Encode(m, options);
  Check(wire.size() >= 2 && wire.compare(wire.size() - 2, 2, "\r\n") == 0);
  Check(wire.find_first_of("\r\n") == wire.size() - 2);
  if (wire.size() > kMaxLineBytes) return;  // a decoded 64 KiB line may grow when re-encoded
  auto again = Decode(wire);
  Check(again.ok() && again->index() == m.index());
  const auto* scan = std::get_if<RangeScannerReading>(&m);
  if (scan == nullptr) return;
  const auto* back = std::get_if<RangeScannerReading>(&*again);
  const int n = static_cast<int>(scan->ranges_m.size());
  if (BeamCount(scan->fov_rad, scan->resolution_rad) != n) return;
  // Consistent before: consistent after, when some truncation the encoder may pick keeps it.
  for (int d = options.decimals; d <= 9; ++d) {
    auto read_back = [d](double v) { return ParseReal(FormatRealTruncated(v, d)); };
    const auto fov = read_back(scan->fov_rad), res = read_back(scan->resolution_rad);
    if (fov.ok() && res.ok() && BeamCount(*fov, *res) == n) {
      Check(BeamCount(back->fov_rad, back->resolution_rad) == n);
      return;
    }
  }
}

void OnLine(const FramedLine& line, std::size_t max, DialectDetector& detector) {
  if (line.too_long) return;
  Check(line.text.size() <= max && line.text.find_first_of("\r\n") == std::string_view::npos);
  (void)ParseLine(line.text, ParseOptions{.allow_stray_text = true});
  auto m = Decode(line.text);
  if (!m) {
    Check(!m.error().what.empty());
    return;
  }
  (void)MessageName(*m);
  const auto before = detector.dialect();
  const auto after = detector.Observe(*m);
  Check(!before || after == before);
  (void)DialectEvidence(*m);
  CheckEncoding(*m, EncodeOptions{});
  for (Dialect d : {Dialect::kUdk, Dialect::kUt2004}) CheckEncoding(*m, ServerFormat(d, *m));
  if (const auto* scan = std::get_if<RangeScannerReading>(&*m)) {
    (void)ToLaserScan(*scan, LaserScanOptions{});
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  // A small bound too, so the too-long path is exercised by small inputs.
  for (std::size_t max : {kMaxLineBytes, std::size_t{64}}) {
    LineFramer framer(max);
    DialectDetector detector;
    const std::size_t cut = size == 0 ? 0 : data[0] % (size + 1);
    auto sink = [max, &detector](const FramedLine& l) { OnLine(l, max, detector); };
    framer.Feed(bytes.substr(0, cut), sink);
    framer.Feed(bytes.substr(cut), sink);
    framer.Finish(sink);
    Check(framer.buffer_capacity() <= max);
  }
  return 0;
}

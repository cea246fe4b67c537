// Internal to the usarsim codec (not part of its API): typed access to segments with errors
// phrased "segment <Key>: ...", and the split of a segment list into items at each {Name}.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/result.h"
#include "usarsim/frames.h"
#include "usarsim/messages.h"
#include "usarsim/segments.h"

// Evaluates a Result expression into `lhs`; on error returns the error from the enclosing function.
#define USARSIM_ASSIGN(lhs, expr)       \
  auto lhs##_r = (expr);                \
  if (!lhs##_r) return lhs##_r.error(); \
  auto lhs = std::move(*lhs##_r)

namespace manifold::usarsim::detail {

using Segments = std::vector<Segment>;

// First segment with `key` (case-insensitive), or nullptr.
const Segment* FindIn(const Segments& segments, std::string_view key);

Error SegmentError(const Segment& segment, const Error& inner);
Error Missing(std::string_view key);

Result<double> Real(const Segment& s);
Result<std::int64_t> Int(const Segment& s);
Result<bool> Bool(const Segment& s);
Result<Vec3> Vector3(const Segment& s);

// Required fields: "missing segment Key" when absent.
Result<double> RequireReal(const Segments& segments, std::string_view key);
Result<Vec3> RequireVec3(const Segments& segments, std::string_view key);
Result<std::string> RequireString(const Segments& segments, std::string_view key);

// Optional fields: empty when absent, an error when present and malformed.
Result<std::optional<double>> OptionalReal(const Segments& segments, std::string_view key);
Result<std::optional<std::int64_t>> OptionalInt(const Segments& segments, std::string_view key);
Result<std::optional<bool>> OptionalBool(const Segments& segments, std::string_view key);
Result<std::optional<Vec3>> OptionalVec3(const Segments& segments, std::string_view key);
std::optional<std::string> OptionalString(const Segments& segments, std::string_view key);

// The head of SEN/CONF/GEO/RES lines: the first {Time} (optional) and {Type} (required, unless
// `type_required` is false) taken out; every other segment stays in order in `rest`.
struct Head {
  std::optional<double> time_s;
  std::string type;
  Segments rest;
};
Result<Head> SplitHead(const Segments& segments, bool type_required = true);

// Items starting at each {Name ...} segment; a grouped {Name F1 Range 2.5} is opened. A
// segment before the first Name is an error.
Result<std::vector<ConfItem>> SplitItems(const Segments& segments);

// Typed decoders by command, called by Decode with the parsed line; errors carry no `where`.
Result<Message> DecodeSen(const Head& head);
Result<Message> DecodeConf(const Head& head);
Result<Message> DecodeGeo(const Head& head);
Result<Message> DecodeNfo(const Segments& segments);

}  // namespace manifold::usarsim::detail

#include "usarsim/numbers.h"

#include <charconv>
#include <cmath>
#include <system_error>

#include "common/text.h"
#include "usarsim/segments.h"

namespace manifold::usarsim {
namespace {


Error NotANumber(std::string_view text, const char* why = "is not a number") {
  return Error{"value '" + Quote(text) + "' " + why, ""};
}

// from_chars on a plain decimal in fixed notation; `text` holds no spaces.
Result<double> ParseFixed(std::string_view text) {
  std::string_view t = text;
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  if (t.empty() || t.front() == '+') return NotANumber(text);
  // Only digits, one sign, one point: refuses "nan", "inf", hex and exponents up front.
  for (std::size_t i = 0; i < t.size(); ++i) {
    const char c = t[i];
    const bool ok = (c >= '0' && c <= '9') || c == '.' || (c == '-' && i == 0);
    if (!ok) return NotANumber(text);
  }
  double v = 0.0;
  const auto [ptr, ec] =
      std::from_chars(t.data(), t.data() + t.size(), v, std::chars_format::fixed);
  if (ec == std::errc::result_out_of_range) return NotANumber(text, "is out of range");
  if (ec != std::errc() || ptr != t.data() + t.size()) return NotANumber(text);
  if (!std::isfinite(v)) return NotANumber(text, "is not finite");
  if (std::fabs(v) > kMaxAbsReal) return NotANumber(text, "is out of range");
  return v;
}

}  // namespace

Result<double> ParseReal(std::string_view text, bool allow_decimal_comma) {
  const std::string_view t = TrimBlanks(text);
  const std::size_t comma = t.find(',');
  if (allow_decimal_comma && comma != std::string_view::npos &&
      t.find_first_of(".,", comma + 1) == std::string_view::npos && t.find('.') > comma) {
    std::string copy(t);
    copy[comma] = '.';
    return ParseFixed(copy);
  }
  return ParseFixed(t);
}

Result<std::int64_t> ParseInt(std::string_view text) {
  std::string_view t = TrimBlanks(text);
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  if (t.empty() || t.front() == '+') return NotANumber(text, "is not an integer");
  std::int64_t v = 0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec == std::errc::result_out_of_range) return NotANumber(text, "is out of range");
  if (ec != std::errc() || ptr != t.data() + t.size()) return NotANumber(text, "is not an integer");
  return v;
}

Result<bool> ParseBool(std::string_view text) {
  const std::string_view t = TrimBlanks(text);
  if (EqualsIgnoreCase(t, "true")) return true;
  if (EqualsIgnoreCase(t, "false")) return false;
  return Error{"value '" + Quote(text) + "' is not True or False", ""};
}

Result<std::vector<double>> ParseRealList(std::string_view text, std::size_t max_items) {
  std::vector<double> out;
  std::string_view rest = TrimBlanks(text);
  if (rest.empty()) return Error{"empty list", ""};
  while (true) {
    std::size_t end = 0;
    while (end < rest.size() && rest[end] != ',' && rest[end] != ' ' && rest[end] != '\t') ++end;
    const std::string_view item = rest.substr(0, end);
    if (item.empty()) return Error{"empty item in list '" + Quote(text) + "'", ""};
    if (out.size() >= max_items)
      return Error{"more than " + std::to_string(max_items) + " items", ""};
    auto v = ParseFixed(item);
    if (!v) return v.error();
    out.push_back(*v);
    rest.remove_prefix(end);
    if (rest.empty()) break;
    // Separator: spaces, or one comma with optional spaces around it.
    rest = TrimBlanks(rest);
    if (!rest.empty() && rest.front() == ',') rest = TrimBlanks(rest.substr(1));
    if (rest.empty()) return Error{"list '" + Quote(text) + "' ends with a separator", ""};
  }
  return out;
}

Result<Vec3> ParseVec3(std::string_view text) {
  auto list = ParseRealList(text, 3);
  if (!list) return list.error();
  if (list->size() != 3) {
    return Error{"value '" + Quote(text) + "' is not 3 numbers", ""};
  }
  return Vec3{(*list)[0], (*list)[1], (*list)[2]};
}

void AppendReal(std::string& out, double v, int decimals) {
  if (std::isnan(v)) {
    out += "nan";
    return;
  }
  if (std::isinf(v)) {
    out += v > 0 ? "inf" : "-inf";
    return;
  }
  if (decimals < 0) decimals = 0;
  if (decimals > 9) decimals = 9;
  v = std::fmax(-1e15, std::fmin(1e15, v));
  char buf[64];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  if (ec != std::errc()) {
    out += '0';
    return;
  }  // cannot happen: 16 + 1 + 9 digits fit
  std::string_view s(buf, static_cast<std::size_t>(ptr - buf));
  // "-0.0000" -> "0.0000": a sign on zero only confuses readers.
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string_view::npos) s.remove_prefix(1);
  out.append(s);
}

std::string FormatReal(double v, int decimals) {
  std::string s;
  AppendReal(s, v, decimals);
  return s;
}

std::string FormatRealTruncated(double v, int decimals) {
  if (!std::isfinite(v)) return FormatReal(v, decimals);
  if (decimals < 0) decimals = 0;
  if (decimals > 9) decimals = 9;
  const double scale = std::pow(10.0, decimals);
  const double nudged = v * scale * (1.0 + 1e-9);
  return FormatReal(std::trunc(nudged) / scale, decimals);
}

void AppendInt(std::string& out, std::int64_t v) {
  char buf[24];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, ec == std::errc() ? ptr : buf);
}

void AppendVec3(std::string& out, const Vec3& v, int decimals) {
  AppendReal(out, v.x, decimals);
  out += ',';
  AppendReal(out, v.y, decimals);
  out += ',';
  AppendReal(out, v.z, decimals);
}

std::string FormatVec3(const Vec3& v, int decimals) {
  std::string s;
  AppendVec3(s, v, decimals);
  return s;
}

}  // namespace manifold::usarsim

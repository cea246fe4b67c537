// Internal to the usarsim codec (not part of its API): the line builder every Encode uses.
// Segments are written `{Key Value}` with one space between them (Touch: none, as UDK writes
// `}{Mount P3AT}`); values are sanitised by AppendSegment; reals follow EncodeOptions.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "usarsim/messages.h"
#include "usarsim/numbers.h"

namespace manifold::usarsim::detail {

// A real as EncodeOptions says: `decimals` digits, rounded or truncated.
inline std::string Num(double v, int decimals, bool truncate) {
  return truncate ? FormatRealTruncated(v, decimals) : FormatReal(v, decimals);
}
inline std::string Num(double v, const EncodeOptions& o) { return Num(v, o.decimals, o.truncate); }
// "x,y,z" the same way.
inline std::string Vec(const Vec3& v, const EncodeOptions& o) {
  return Num(v.x, o) + ',' + Num(v.y, o) + ',' + Num(v.z, o);
}

class Line {
 public:
  explicit Line(std::string_view command) : out_(command) {}
  Line& Str(std::string_view key, std::string_view value) {
    AppendSegment(out_, key, Clean(key, value));
    return *this;
  }
  // A segment right after the previous one, without the space.
  Line& Touch(std::string_view key, std::string_view value) {
    std::string segment;
    AppendSegment(segment, key, Clean(key, value));
    out_ += segment;
    return *this;
  }
  Line& Real(std::string_view key, double v, const EncodeOptions& o) { return Str(key, Num(v, o)); }
  Line& Int(std::string_view key, std::int64_t v) {
    std::string text;
    AppendInt(text, v);
    return Str(key, text);
  }
  Line& Bool(std::string_view key, bool v) { return Str(key, v ? "True" : "False"); }
  Line& Vector(std::string_view key, const Vec3& v, const EncodeOptions& o) {
    return Str(key, Vec(v, o));
  }
  // Times are always rounded: a truncated scan time could read earlier than the rounded
  // odometry of the same instant.
  Line& Time(const std::optional<double>& t, const EncodeOptions& o) {
    return t ? Str("Time", Num(*t, o.time_decimals, false)) : *this;
  }
  // A UT2004 grouped item: {Name n Key1 v1 Key2 v2 ...}; n and the values hold no spaces.
  Line& Group(std::string_view name,
              const std::vector<std::pair<std::string_view, std::string>>& fields) {
    std::string value = Token(name);
    for (const auto& [key, v] : fields) value += ' ' + Token(key) + ' ' + Token(v);
    AppendSegment(out_, "Name", value);
    return *this;
  }
  Line& Segments(const std::vector<Segment>& segments) {
    for (const Segment& s : segments) Str(s.key, s.value);
    return *this;
  }
  std::string Done() { return std::move(out_) + "\r\n"; }

 private:
  // Names and types never hold spaces on the wire: a space would make {Name a b} read as a
  // UT2004 grouped segment.
  static std::string Clean(std::string_view key, std::string_view value) {
    std::string v(value);
    if (key == "Name" || key == "Type" || key == "ClassName") {
      for (char& c : v) c = (c == ' ' || c == '\t') ? '_' : c;
    }
    return v;
  }
  static std::string Token(std::string_view text) {
    std::string t(text.empty() ? std::string_view("_") : text);
    for (char& c : t) c = (c == ' ' || c == '\t') ? '_' : c;
    return t;
  }
  std::string out_;
};

}  // namespace manifold::usarsim::detail

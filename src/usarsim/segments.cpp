#include "usarsim/segments.h"

#include "common/text.h"

namespace manifold::usarsim {
namespace {

char Lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

Error ParseError(std::string what, std::size_t column) {
  return Error{std::move(what), "column " + std::to_string(column + 1)};
}

// Protocol text is ASCII; control bytes (NUL included, tab excepted) and bytes >= 0x80 are
// refused so nothing binary travels on into logs or names.
Status CheckBytes(std::string_view line) {
  for (std::size_t i = 0; i < line.size(); ++i) {
    const auto c = static_cast<unsigned char>(line[i]);
    if ((c < 0x20 && c != '\t') || c >= 0x7F) {
      return ParseError("byte " + Quote(line.substr(i, 1)) + " is not printable ASCII", i);
    }
  }
  return OkStatus();
}

// The text before the first '{': the command word.
Status ParseCommand(std::string_view head, ParsedLine& out, const ParseOptions& options) {
  head = TrimBlanks(head);
  if (head.find('}') != std::string_view::npos)
    return ParseError("stray '}' before any segment", 0);
  const std::size_t space = head.find_first_of(" \t");
  if (space == std::string_view::npos) {
    out.command = std::string(head);
    return OkStatus();
  }
  if (!options.allow_stray_text) {
    return ParseError("text outside braces: '" + Quote(head.substr(space)) + "'", space);
  }
  out.command = std::string(head.substr(0, space));
  out.stray.emplace_back(TrimBlanks(head.substr(space)));
  return OkStatus();
}

// Splits the inside of one brace pair at its first space.
Result<Segment> ParseSegment(std::string_view inside, std::size_t column) {
  inside = TrimBlanks(inside);
  const std::size_t space = inside.find_first_of(" \t");
  Segment seg;
  seg.key = std::string(inside.substr(0, space));
  if (seg.key.empty()) return ParseError("empty key", column);
  if (space != std::string_view::npos) seg.value = std::string(TrimBlanks(inside.substr(space)));
  return seg;
}

}  // namespace

bool EqualsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (Lower(a[i]) != Lower(b[i])) return false;
  }
  return true;
}

const Segment* ParsedLine::Find(std::string_view key, std::size_t from) const {
  const std::size_t i = IndexOf(key, from);
  return i < segments.size() ? &segments[i] : nullptr;
}

std::size_t ParsedLine::IndexOf(std::string_view key, std::size_t from) const {
  for (std::size_t i = from; i < segments.size(); ++i) {
    if (EqualsIgnoreCase(segments[i].key, key)) return i;
  }
  return segments.size();
}

bool ParsedLine::CommandIs(std::string_view word) const { return EqualsIgnoreCase(command, word); }

Result<ParsedLine> ParseLine(std::string_view line, const ParseOptions& options) {
  while (!line.empty() && (line.back() == '\r' || line.back() == '\n')) line.remove_suffix(1);
  if (TrimBlanks(line).empty()) return ParseError("empty line", 0);
  if (auto ok = CheckBytes(line); !ok) return ok.error();
  ParsedLine out;
  std::size_t pos = line.find('{');
  if (auto ok = ParseCommand(line.substr(0, pos), out, options); !ok) return ok.error();
  while (pos < line.size()) {
    const std::size_t close = line.find('}', pos + 1);
    const std::size_t open = line.find('{', pos + 1);
    if (close == std::string_view::npos) return ParseError("unclosed '{'", pos);
    if (open < close) return ParseError("'{' inside a segment", open);
    auto seg = ParseSegment(line.substr(pos + 1, close - pos - 1), pos);
    if (!seg) return seg.error();
    out.segments.push_back(std::move(*seg));
    // Between segments only spaces are allowed (or stray text, when the caller says so).
    const std::string_view between = line.substr(
        close + 1, open == std::string_view::npos ? std::string_view::npos : open - close - 1);
    if (!TrimBlanks(between).empty()) {
      if (!options.allow_stray_text) {
        return ParseError("text outside braces: '" + Quote(TrimBlanks(between)) + "'", close + 1);
      }
      out.stray.emplace_back(TrimBlanks(between));
    }
    pos = open;
  }
  return out;
}

Result<std::vector<Segment>> SplitGrouped(const Segment& segment) {
  std::vector<std::string_view> tokens{segment.key};
  std::string_view rest = TrimBlanks(segment.value);
  while (!rest.empty()) {
    std::size_t end = rest.find_first_of(" \t");
    if (end == std::string_view::npos) end = rest.size();
    tokens.push_back(rest.substr(0, end));
    rest = TrimBlanks(rest.substr(end));
  }
  std::vector<Segment> out;
  for (std::size_t i = 0; i < tokens.size();) {
    if (i + 1 >= tokens.size()) {
      return Error{"key '" + Quote(tokens[i]) + "' has no value in '" + Quote(segment.value) + "'",
                   "segment " + segment.key};
    }
    Segment s{std::string(tokens[i]), std::string(tokens[i + 1])};
    i += 2;
    // A vector written "0.1, 0.2, 0.3" spans tokens: keep joining while a comma links them.
    while (i < tokens.size() && (s.value.back() == ',' || tokens[i].front() == ',')) {
      s.value += tokens[i++];
    }
    out.push_back(std::move(s));
  }
  return out;
}

void AppendSegment(std::string& out, std::string_view key, std::string_view value) {
  auto clean = [&out](std::string_view text, bool no_space) {
    for (char c : text) {
      const auto u = static_cast<unsigned char>(c);
      const bool bad = c == '{' || c == '}' || u < 0x20 || u >= 0x7F || (no_space && c == ' ');
      out += bad ? '_' : c;
    }
  };
  if (!out.empty()) out += ' ';
  out += '{';
  clean(key.empty() ? std::string_view("_") : key, true);
  if (!value.empty()) {
    out += ' ';
    clean(value, false);
  }
  out += '}';
}

std::string Quote(std::string_view value) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  const std::size_t n = value.size() < 40 ? value.size() : 40;
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(value[i]);
    if (c >= 0x20 && c < 0x7F) {
      out += static_cast<char>(c);
    } else {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  if (value.size() > n) out += "...";
  return out;
}

}  // namespace manifold::usarsim

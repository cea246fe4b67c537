#include "web/json_reader.h"

#include <charconv>
#include <cmath>
#include <cstdint>

namespace manifold::web {

namespace {

class Parser {
 public:
  Parser(std::string_view text, const JsonLimits& limits) : text_(text), limits_(limits) {}

  Result<JsonValue> ParseDocument() {
    JsonValue value;
    if (!ParseValue(&value, 0)) return Fail();
    SkipSpace();
    if (pos_ != text_.size()) {
      error_ = "unexpected text after the value";
      return Fail();
    }
    return value;
  }

 private:
  Error Fail() const { return Error{error_, "JSON at byte " + std::to_string(pos_)}; }

  void SkipSpace() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' ||
                                   text_[pos_] == '\n' || text_[pos_] == '\r')) {
      ++pos_;
    }
  }

  bool Expect(char c, const char* what) {
    SkipSpace();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    error_ = std::string("expected ") + what;
    return false;
  }

  bool Literal(std::string_view word, JsonValue value, JsonValue* out) {
    if (text_.substr(pos_, word.size()) != word) {
      error_ = "unknown literal";
      return false;
    }
    pos_ += word.size();
    *out = std::move(value);
    return true;
  }

  bool ParseValue(JsonValue* out, int depth) {
    SkipSpace();
    if (pos_ >= text_.size()) {
      error_ = "unexpected end";
      return false;
    }
    switch (text_[pos_]) {
      case '{':
        return ParseObject(out, depth + 1);
      case '[':
        return ParseArray(out, depth + 1);
      case '"': {
        std::string s;
        if (!ParseString(&s)) return false;
        *out = JsonValue(std::move(s));
        return true;
      }
      case 't':
        return Literal("true", JsonValue(true), out);
      case 'f':
        return Literal("false", JsonValue(false), out);
      case 'n':
        return Literal("null", JsonValue(), out);
      default:
        return ParseNumber(out);
    }
  }

  bool CheckDepth(int depth) {
    if (depth <= limits_.max_depth) return true;
    error_ = "nested deeper than " + std::to_string(limits_.max_depth);
    return false;
  }

  bool ParseArray(JsonValue* out, int depth) {
    if (!CheckDepth(depth)) return false;
    ++pos_;  // [
    JsonValue::Array items;
    SkipSpace();
    if (pos_ < text_.size() && text_[pos_] == ']') {
      ++pos_;
      *out = JsonValue(std::move(items));
      return true;
    }
    while (true) {
      JsonValue item;
      if (!ParseValue(&item, depth)) return false;
      items.push_back(std::move(item));
      SkipSpace();
      if (pos_ < text_.size() && text_[pos_] == ',') {
        ++pos_;
        continue;
      }
      if (!Expect(']', "',' or ']'")) return false;
      *out = JsonValue(std::move(items));
      return true;
    }
  }

  bool ParseObject(JsonValue* out, int depth) {
    if (!CheckDepth(depth)) return false;
    ++pos_;  // {
    JsonValue::Object members;
    SkipSpace();
    if (pos_ < text_.size() && text_[pos_] == '}') {
      ++pos_;
      *out = JsonValue(std::move(members));
      return true;
    }
    while (true) {
      SkipSpace();
      std::string key;
      if (pos_ >= text_.size() || text_[pos_] != '"') {
        error_ = "expected a member name";
        return false;
      }
      if (!ParseString(&key) || !Expect(':', "':'")) return false;
      JsonValue value;
      if (!ParseValue(&value, depth)) return false;
      members.emplace_back(std::move(key), std::move(value));
      SkipSpace();
      if (pos_ < text_.size() && text_[pos_] == ',') {
        ++pos_;
        continue;
      }
      if (!Expect('}', "',' or '}'")) return false;
      *out = JsonValue(std::move(members));
      return true;
    }
  }

  bool ParseHex4(std::uint32_t* code) {
    if (pos_ + 4 > text_.size()) {
      error_ = "short \\u escape";
      return false;
    }
    const char* first = text_.data() + pos_;
    const auto [end, ec] = std::from_chars(first, first + 4, *code, 16);
    if (ec != std::errc() || end != first + 4) {
      error_ = "bad \\u escape";
      return false;
    }
    pos_ += 4;
    return true;
  }

  static void AppendUtf8(std::string* s, std::uint32_t cp) {
    if (cp < 0x80) {
      s->push_back(static_cast<char>(cp));
    } else if (cp < 0x800) {
      s->push_back(static_cast<char>(0xC0 | (cp >> 6)));
      s->push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else if (cp < 0x10000) {
      s->push_back(static_cast<char>(0xE0 | (cp >> 12)));
      s->push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
      s->push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else {
      s->push_back(static_cast<char>(0xF0 | (cp >> 18)));
      s->push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
      s->push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
      s->push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    }
  }

  // After "\u": one code point, a surrogate pair joined; a lone surrogate becomes U+FFFD.
  bool ParseUnicodeEscape(std::string* s) {
    std::uint32_t cp = 0;
    if (!ParseHex4(&cp)) return false;
    if (cp >= 0xD800 && cp < 0xDC00 && text_.substr(pos_, 2) == "\\u") {
      pos_ += 2;
      std::uint32_t low = 0;
      if (!ParseHex4(&low)) return false;
      cp = (low >= 0xDC00 && low < 0xE000) ? 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00)
                                           : 0xFFFD;
    } else if (cp >= 0xD800 && cp < 0xE000) {
      cp = 0xFFFD;
    }
    AppendUtf8(s, cp);
    return true;
  }

  bool ParseEscape(std::string* s) {
    if (pos_ >= text_.size()) {
      error_ = "unterminated string";
      return false;
    }
    const char c = text_[pos_++];
    switch (c) {
      case '"':
        s->push_back('"');
        return true;
      case '\\':
        s->push_back('\\');
        return true;
      case '/':
        s->push_back('/');
        return true;
      case 'b':
        s->push_back('\b');
        return true;
      case 'f':
        s->push_back('\f');
        return true;
      case 'n':
        s->push_back('\n');
        return true;
      case 'r':
        s->push_back('\r');
        return true;
      case 't':
        s->push_back('\t');
        return true;
      case 'u':
        return ParseUnicodeEscape(s);
      default:
        error_ = "bad escape";
        return false;
    }
  }

  bool ParseString(std::string* s) {
    ++pos_;  // "
    while (pos_ < text_.size()) {
      const char c = text_[pos_++];
      if (c == '"') return true;
      if (static_cast<unsigned char>(c) < 0x20) {
        error_ = "control character in a string";
        return false;
      }
      if (c == '\\') {
        if (!ParseEscape(s)) return false;
      } else {
        s->push_back(c);
      }
    }
    error_ = "unterminated string";
    return false;
  }

  // RFC 8259 grammar: -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
  bool ParseNumber(JsonValue* out) {
    const std::size_t start = pos_;
    auto digits = [&] {
      const std::size_t from = pos_;
      while (pos_ < text_.size() && text_[pos_] >= '0' && text_[pos_] <= '9') ++pos_;
      return pos_ > from;
    };
    if (pos_ < text_.size() && text_[pos_] == '-') ++pos_;
    const std::size_t int_start = pos_;
    if (!digits() || (text_[int_start] == '0' && pos_ - int_start > 1)) {
      error_ = "bad number";
      return false;
    }
    if (pos_ < text_.size() && text_[pos_] == '.' && (++pos_, !digits())) {
      error_ = "bad fraction";
      return false;
    }
    if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
      ++pos_;
      if (pos_ < text_.size() && (text_[pos_] == '+' || text_[pos_] == '-')) ++pos_;
      if (!digits()) {
        error_ = "bad exponent";
        return false;
      }
    }
    double v = 0.0;
    const auto [end, ec] = std::from_chars(text_.data() + start, text_.data() + pos_, v);
    if (ec != std::errc() || end != text_.data() + pos_ || !std::isfinite(v)) {
      error_ = "number out of range";
      return false;
    }
    *out = JsonValue(v);
    return true;
  }

  std::string_view text_;
  JsonLimits limits_;
  std::size_t pos_ = 0;
  std::string error_;
};

}  // namespace

const JsonValue* JsonValue::Find(std::string_view key) const {
  const Object* members = object();
  if (members == nullptr) return nullptr;
  const JsonValue* found = nullptr;
  for (const auto& [k, v] : *members) {
    if (k == key) found = &v;
  }
  return found;
}

Result<JsonValue> ParseJson(std::string_view text, const JsonLimits& limits) {
  return Parser(text, limits).ParseDocument();
}

}  // namespace manifold::web

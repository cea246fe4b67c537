// A small JSON reader (RFC 8259) for the messages a viewer sends. It builds a tree of values;
// it is strict (no comments, no trailing commas, one value per text), bounded in nesting depth,
// and never throws: a malformed text is an Error that says where. Inputs are small (the server caps
// a WebSocket message at a few KB), so a tree is cheaper to reason about than a streaming parser.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "common/result.h"

namespace manifold::web {

class JsonValue {
 public:
  using Array = std::vector<JsonValue>;
  using Object = std::vector<std::pair<std::string, JsonValue>>;  // in text order

  JsonValue() = default;  // null
  explicit JsonValue(bool b) : v_(b) {}
  explicit JsonValue(double d) : v_(d) {}
  explicit JsonValue(std::string s) : v_(std::move(s)) {}
  explicit JsonValue(Array a) : v_(std::move(a)) {}
  explicit JsonValue(Object o) : v_(std::move(o)) {}

  bool is_null() const { return v_.index() == 0; }
  const bool* bool_value() const { return std::get_if<bool>(&v_); }
  const double* number() const { return std::get_if<double>(&v_); }
  const std::string* string() const { return std::get_if<std::string>(&v_); }
  const Array* array() const { return std::get_if<Array>(&v_); }
  const Object* object() const { return std::get_if<Object>(&v_); }

  // The member `key` of an object (the last one when repeated); nullptr when absent or when this
  // is not an object.
  const JsonValue* Find(std::string_view key) const;

 private:
  std::variant<std::nullptr_t, bool, double, std::string, Array, Object> v_ = nullptr;
};

struct JsonLimits {
  int max_depth = 16;  // nested arrays/objects
};

// Parses one JSON text. Errors name the byte offset.
Result<JsonValue> ParseJson(std::string_view text, const JsonLimits& limits = {});

}  // namespace manifold::web

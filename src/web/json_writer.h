// Writing JSON by appending to a string: the pieces the view encoder (view_json.h) is made of.
// Output is always valid JSON (RFC 8259), whatever the input bytes.
#pragma once

#include <string>
#include <string_view>

namespace manifold::web {

// Appends `s` as a JSON string literal (quotes, escapes; control characters as \u00XX). Bytes
// that are not valid UTF-8 are replaced by U+FFFD, so the output is always valid JSON.
void AppendJsonString(std::string* out, std::string_view s);
// Appends a number with at most `decimals` decimals, trailing zeros dropped; a non-finite value
// becomes null (JSON has no NaN).
void AppendJsonNumber(std::string* out, double v, int decimals);
void AppendJsonInt(std::string* out, long long v);

}  // namespace manifold::web

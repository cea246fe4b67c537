// The generic USARSim line grammar (PROTOCOL.md Part 2 §2): `COMMAND {Key Value} {Key Value}`.
// A segment splits at its first space; keys and command words compare case-insensitively;
// segments may touch (`}{`); repeated keys keep their order. UT2004 grouped segments such as
// `{Name F1 Range 2.5}` stay one segment {Name, "F1 Range 2.5"}; SplitGrouped() opens them.
// Pure functions: no I/O, no exceptions, bounded work per byte.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "common/result.h"

namespace manifold::usarsim {

struct Segment {
  std::string key;
  std::string value;  // trimmed; may be empty ({End}) or hold spaces (grouped form)
};

struct ParseOptions {
  // Keep text found outside braces (e.g. a trailing `...` elision in quoted samples) in
  // ParsedLine::stray instead of failing. Decode() always parses strictly.
  bool allow_stray_text = false;
};

struct ParsedLine {
  std::string command;             // as written; may be empty (USARTruth replies have none)
  std::vector<Segment> segments;   // in wire order
  std::vector<std::string> stray;  // only with ParseOptions::allow_stray_text

  // First segment whose key equals `key` case-insensitively, at index >= from; nullptr if none.
  const Segment* Find(std::string_view key, std::size_t from = 0) const;
  // Index of that segment, or segments.size().
  std::size_t IndexOf(std::string_view key, std::size_t from = 0) const;
  bool CommandIs(std::string_view word) const;
};

// Parses one line (no CR/LF inside; surrounding spaces ignored). Errors: empty line, control
// or non-ASCII bytes, unclosed brace, '{' inside a segment, stray '}', empty key, text outside
// braces (unless allowed), a command word holding spaces.
Result<ParsedLine> ParseLine(std::string_view line, const ParseOptions& options = {});

// Opens a grouped segment: {Name F1 Range 2.5} -> [{Name,F1}, {Range,2.5}]. Tokens alternate
// key, value; a value continues over tokens joined by commas ("0.1, 0.2, 0.3"). A flat segment
// comes back as itself. Error when a key has no value.
Result<std::vector<Segment>> SplitGrouped(const Segment& segment);

// ASCII case-insensitive equality.
bool EqualsIgnoreCase(std::string_view a, std::string_view b);

// Writes `{key value}` (with a leading space when `out` is not empty). Braces, CR, LF and other
// control bytes in key or value are replaced by '_' so a line can never be broken by a value;
// spaces in the key become '_' too.
void AppendSegment(std::string& out, std::string_view key, std::string_view value);

// A short printable rendering of a value for error messages: at most 40 chars, non-printable
// bytes as \xNN.
std::string Quote(std::string_view value);

}  // namespace manifold::usarsim

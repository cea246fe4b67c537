// Small text helpers shared by the modules: fixed-decimal numbers for status lines and
// summaries, and blank trimming for line-based formats.
#pragma once

#include <string>
#include <string_view>

namespace manifold {

// v with exactly `decimals` digits after the point ("%.*f", the C locale's point).
std::string FixedDecimals(double v, int decimals);

// The wall-clock time now in a strftime format, UTC or local.
std::string FormatWallClockNow(const char* strftime_format, bool utc);

// s without leading and trailing spaces and tabs.
std::string_view TrimBlanks(std::string_view s);

}  // namespace manifold

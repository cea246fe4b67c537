// Locale-independent number reading and writing for the USARSim protocol (PROTOCOL.md Part 1:
// '.' decimals, no exponent; input also takes vectors separated by ',' or whitespace or ", ",
// and a decimal comma in a scalar, "1,00", as a Dutch-locale client sends). Built on
// std::from_chars / std::to_chars only, never strtod/printf. Errors say what, not where.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "common/result.h"
#include "usarsim/frames.h"

namespace manifold::usarsim {

// Largest magnitude accepted for a real (metres, seconds, radians, rad/s, ...).
inline constexpr double kMaxAbsReal = 1e9;

// A finite real, |v| <= kMaxAbsReal, fixed notation ("-1.5", ".4", "+2", "3."); a single
// decimal comma ("1,00") is read as a point when `allow_decimal_comma`. Surrounding spaces ok.
Result<double> ParseReal(std::string_view text, bool allow_decimal_comma = true);
// A decimal integer (optional sign), in int64 range.
Result<std::int64_t> ParseInt(std::string_view text);
// True/False in any case.
Result<bool> ParseBool(std::string_view text);
// A list of reals separated by ',' (optionally with spaces around it) or by whitespace.
// No decimal commas here. Fails on an empty item (",,"), an empty list or more than max_items.
Result<std::vector<double>> ParseRealList(std::string_view text, std::size_t max_items = 65536);
// Exactly three reals (x,y,z or roll,pitch,yaw).
Result<Vec3> ParseVec3(std::string_view text);

// Fixed notation with `decimals` digits (0..9), rounded to nearest, "-0.0000" written as
// "0.0000", never an exponent. Non-finite values are written "nan"/"inf"/"-inf" so that a
// receiver rejects them; magnitudes above 1e15 are clamped to +-1e15.
void AppendReal(std::string& out, double v, int decimals = 4);
std::string FormatReal(double v, int decimals = 4);
// The same, truncated toward zero as USARSim's UnitsConverter.FloatString does (after a 1e-9
// relative nudge so 0.0174 stays 0.0174). Used for laser Resolution/FOV so that a receiver's
// floor(FOV/Resolution)+1 gives the sender's beam count.
std::string FormatRealTruncated(double v, int decimals = 4);
void AppendInt(std::string& out, std::int64_t v);
// "x,y,z" with AppendReal.
void AppendVec3(std::string& out, const Vec3& v, int decimals = 4);
std::string FormatVec3(const Vec3& v, int decimals = 4);

}  // namespace manifold::usarsim

// The two USARSim dialects manifold speaks (PROTOCOL.md Part 2 §7; src/usarsim/PROTOCOL-NOTES.md
// says what each one sends and where manifold departs from it):
//   - kUdk: USARSim for UDK-2013 (RoboCup 2011-2013). STA {Time} {Battery} first, flat items,
//     ranges truncated to 2 decimals, no rescue sensors (manifold adds RFID and victims).
//   - kUt2004: USARSim 3.x on Unreal Tournament 2004 (RoboCup 2006-2010). STA {Type} first and
//     {View}, grouped items ({Name n Location .. Mount HARD}), RFIDTag without Time, victims
//     as VictSensor body parts.
// Decode() reads both; Encode() writes the layout EncodeOptions::dialect names. A
// DialectDetector tells a server's dialect from the first lines it sends. Pure.
#pragma once

#include <optional>
#include <string_view>

#include "usarsim/messages.h"

namespace manifold::usarsim {

// "udk" or "ut2004".
std::string_view DialectName(Dialect dialect);
// The dialect of a name (case-insensitive; "ut2004" also as "ut"), or nullopt.
std::optional<Dialect> ParseDialect(std::string_view name);

// How a real server of `dialect` writes the numbers of `message` (UDK: UnitsConverter
// FloatString truncates to 4 digits, float->string rounds to 4, vector->string to 2, ranges
// and GroundTruth are truncated to 2 and 3; UT2004: STA and laser Time with 2 digits, the
// rest as MOAST quotes it). Client commands get the defaults.
EncodeOptions ServerFormat(Dialect dialect, const Message& message);

// What one message says about the dialect of the server that sent it, if anything:
// STA with {View} -> kUt2004, STA with {Time} and {Battery} but no {View} -> kUdk (UDK's
// GetStatus never writes View, UT2004's always does), SEN {Type RFIDTag} -> kUt2004, a
// VictSensor NoVictims line without Name -> kUt2004. Client commands say nothing.
std::optional<Dialect> DialectEvidence(const Message& message);

// Decides on the first message with evidence; later evidence that disagrees is counted, not
// followed (a server does not change dialect within a session).
class DialectDetector {
 public:
  // Returns the dialect once known (from this message or an earlier one).
  std::optional<Dialect> Observe(const Message& message);
  std::optional<Dialect> dialect() const { return dialect_; }
  // Messages seen since the decision whose evidence pointed the other way.
  int conflicts() const { return conflicts_; }
  void Reset() { *this = DialectDetector(); }

 private:
  std::optional<Dialect> dialect_;
  int conflicts_ = 0;
};

}  // namespace manifold::usarsim

// The simulator's readings as USARSim lines (PROTOCOL.md Part 1, "What the server sends"):
// each world-frame event becomes the codec's wire-frame message, converted by usarsim/frames.h
// (the one conversion function), and is encoded by usarsim/messages.h. Also the CONF / GEO
// replies for Robot, RangeScanner, RFID and VictRFID. Pure functions.
#pragma once

#include <string>
#include <string_view>

#include "sim/sensor_events.h"
#include "sim/sim_options.h"
#include "usarsim/messages.h"

namespace manifold::sim::server {

struct WireNames {
  std::string laser = "Scanner1";
  std::string robot_model = "P2AT";
};

// Appends the line of one reading (CR LF terminated) to `out`.
void AppendEvent(const SensorEvent& event, const SimOptions& options, const WireNames& names,
                 const usarsim::EncodeOptions& encode, std::string* out);

// CONF / GEO reply for a type (Robot, RangeScanner, RFID, VictRFID; case-insensitive); an
// empty string when the type is unknown or `name` (if given) matches no item, as UDK does.
std::string ConfLine(std::string_view type, const std::optional<std::string>& name,
                     const SimOptions& options, const WireNames& names,
                     const usarsim::EncodeOptions& encode);
std::string GeoLine(std::string_view type, const std::optional<std::string>& name,
                    const SimOptions& options, const WireNames& names,
                    const usarsim::EncodeOptions& encode);

}  // namespace manifold::sim::server

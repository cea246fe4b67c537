// The simulator's readings as USARSim lines (PROTOCOL.md Part 1, "What the server sends") in
// the dialect the options name (usarsim/dialect.h): each world-frame event becomes the codec's
// wire-frame message, converted by usarsim/frames.h (the one conversion function), and is
// encoded with the number format of a real server of that dialect (usarsim::ServerFormat).
// Also the CONF / GEO replies for the robot and each sensor it carries (wire_conf.cpp).
// Pure functions.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "sim/sensor_events.h"
#include "sim/sim_options.h"
#include "usarsim/messages.h"

namespace manifold::sim::server {

// What the lines of one robot need besides the reading itself.
struct WireContext {
  const SimOptions* options = nullptr;  // never null when used
  std::string robot_class = "P2AT";     // as INIT named it, without "USARBot."
  bool light = false;                   // headlights (DRIVE {Light}), echoed in STA
  usarsim::Dialect dialect() const { return options->WireDialect(); }
};

// Height of the laser and the INS above the robot centre (P3AT ini: Z=-0.2): wire z = -0.2.
inline constexpr double kSensorMountHeightM = 0.2;

// Appends the line of one reading (CR LF terminated) to `out`; nothing for a reading the
// dialect does not send (a UT2004 RFIDTag line with no tag in range).
void AppendEvent(const SensorEvent& event, const WireContext& wire, std::string* out);

// The reply to GETCONF / GETGEO {Type type} [{Name name}]: the robot for type "Robot" (exact,
// as both servers compare it), else every carried sensor of that type (case-insensitive) whose
// name matches. Without a match UDK sends nothing (an empty string here) and UT2004 an empty
// `CONF {Type t} [{Name n}]`.
std::string ConfLine(std::string_view type, const std::optional<std::string>& name,
                     const WireContext& wire);
std::string GeoLine(std::string_view type, const std::optional<std::string>& name,
                    const WireContext& wire);

}  // namespace manifold::sim::server

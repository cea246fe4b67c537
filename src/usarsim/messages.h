// The USARSim text protocol as typed messages: plain structs with values as on the wire (wire
// frame, metres, radians, seconds; convert with frames.h), one Decode for any line and one
// Encode per message. Normative profile: /work/shared/usarsim/PROTOCOL.md Part 1; variants
// accepted on input: Part 2 (USARSim UDK-2013 and UT2004 3.x sources, see its §0).
//
// Decode never throws and never reads out of bounds; bad input gives an Error with where =
// "<COMMAND> [<Type>]" and what = "segment <Key>: ...". Numbers must be finite, |v| <= 1e9,
// written without exponent (numbers.h). Decode reads both dialects (dialect.h) and every input
// variant of Part 2. Encode writes the layout of EncodeOptions::dialect (UDK by default),
// locale-independent, '.' decimals, no exponent, EncodeOptions::decimals digits (rounded, or
// truncated like USARSim's UnitsConverter.FloatString), and ends with "\r\n". Exceptions:
// laser Resolution/FOV (SEN and CONF) are truncated to the fewest digits (at least `decimals`)
// from which floor(FOV/Resolution)+1 gives the beam count back (laser.h AngleDecimals); STA
// LightIntensity is an integer; Normalized is written lower case.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "common/result.h"
#include "usarsim/frames.h"
#include "usarsim/readings.h"
#include "usarsim/segments.h"

namespace manifold::usarsim {

// ---- server -> client ------------------------------------------------------------------
struct NfoBanner {  // NFO {Gametype BotDeathMatch} {Level <world>} {TimeLimit <minutes>}
  std::string gametype = "BotDeathMatch";
  std::string level;
  std::int64_t time_limit_min = 0;
};

struct StartPose {  // wire frame
  std::string tag;
  Vec3 location;
  Vec3 rotation;  // roll, pitch, yaw
};
// NFO {StartPoses n} {tag x,y,z r,p,y tag ...}. Decode also takes one segment per pose and
// {Name tag Location .. Orientation ..}; Encode writes the UDK single-segment layout.
struct NfoStartPoses {
  std::vector<StartPose> poses;
};

// STA: every field is optional on input (UDK and UT2004 layouts differ, Part 2 §6.2); Encode
// writes the present ones in UDK order, then View, then `extra` (flippers, joints) in order.
struct Sta {
  std::optional<double> time_s;
  std::optional<std::int64_t> battery_s;  // seconds of battery left
  std::string type = "GroundVehicle";
  std::optional<bool> light_toggle;
  std::optional<double> light_intensity;
  std::optional<double> front_steer_rad;
  std::optional<double> rear_steer_rad;
  std::optional<std::int64_t> view;
  std::vector<Segment> extra;
};

// CONF {Type GroundVehicle} {Name n} {SteeringType s} {Mass} {MaxSpeed} {MaxTorque} ...
struct RobotConf {
  std::string type = "GroundVehicle";
  std::string name;
  std::string steering_type = "SkidSteered";
  double mass_kg = 0.0;
  double max_speed = 0.0;  // wheel spin, rad/s
  double max_torque = 0.0;
  double max_front_steer_rad = 0.0;
  double max_rear_steer_rad = 0.0;
};
// GEO {Type GroundVehicle} {Name n} {Dimensions x,y,z} {COG x,y,z} {WheelRadius} ...
struct RobotGeo {
  std::string type = "GroundVehicle";
  std::string name;
  Vec3 dimensions_m;
  Vec3 cog_m;
  double wheel_radius_m = 0.0;
  double wheel_separation_m = 0.0;
  double wheel_base_m = 0.0;
};

// CONF {Type RangeScanner} {Name n} {MaxRange} {MinRange} {Resolution} {Fov} {Panning} {Tilting}
// (one item per scanner; UT2004's "Paning" accepted).
struct RangeScannerConfItem {
  std::string name;
  double max_range_m = 0.0;
  double min_range_m = 0.0;
  double resolution_rad = 0.0;
  double fov_rad = 0.0;
  std::optional<bool> panning;
  std::optional<bool> tilting;
};
struct RangeScannerConf {
  std::vector<RangeScannerConfItem> items;
};

// GEO {Type t} {Name n} {Location x,y,z} {Orientation r,p,y} [{Mount m}] [{MountLink i}] ...,
// flat (UDK) or grouped (UT2004) items, relative to the mount, wire frame. Any sensor type.
struct GeoItem {
  std::string name;
  Pose3 pose;
  std::string mount;  // may be empty
  std::optional<std::int64_t> mount_link;
};
struct SensorGeo {
  std::string type;
  std::vector<GeoItem> items;
};

// Any other CONF (RFID, VictRFID, VictSensor, INS, Sonar, Camera, MisPkg, ...) and GEO of
// non-sensor types (MisPkg, Actuator, robots other than GroundVehicle): items split at each
// {Name}, fields kept raw in order. `command` is "CONF" or "GEO".
struct ConfItem {
  std::string name;
  std::vector<Segment> fields;
};
struct GenericConf {
  std::string command = "CONF";
  std::string type;
  std::vector<ConfItem> items;
};

// RES [{Time t}] {Type t} {Name n} {Status OK|Failed} [extra...], e.g. the RFIDReleaser reply.
struct Res {
  std::optional<double> time_s;
  std::string type;
  std::string name;
  std::string status;
  std::vector<Segment> extra;
};

// ---- client -> server ------------------------------------------------------------------
// INIT {ClassName c} {Name n} ({Start tag} | {Location x,y,z} [{Rotation r,p,y}])
struct Init {
  std::string class_name = "USARBot.P2AT";
  std::string name;  // may be empty on input
  std::optional<std::string> start;
  std::optional<Vec3> location;
  std::optional<Vec3> rotation;
};
// DRIVE {Left l} {Right r} [{Normalized b}] [{Light b}] [{Flip b}]: rad/s, or percent when
// normalized. NaN/inf rejected by Decode (the server ignores such a DRIVE).
struct Drive {
  double left = 0.0;
  double right = 0.0;
  std::optional<bool> normalized;  // written lower case ("true"), UDK compares case-sensitively
  std::optional<bool> light;
  std::optional<bool> flip;
};
struct GetStartPoses {};
struct GetConf {  // GETCONF {Type t} [{Name n}]
  std::string type;
  std::optional<std::string> name;
};
struct GetGeo {  // GETGEO {Type t} [{Name n}]
  std::string type;
  std::optional<std::string> name;
};
// SET {Type t} {Name n} {Opcode op} [{Params p}], e.g. {Type RFIDReleaser} {Name Gun} {Opcode
// Release}.
struct Set {
  std::string type;
  std::string name;
  std::string opcode;
  std::optional<std::string> params;
};

using Message = std::variant<NfoBanner, NfoStartPoses, Sta, RangeScannerReading, OdometryReading,
                             InsReading, GroundTruthReading, RfidReading, VictRfidReading,
                             VictSensorReading, TouchReading, EncoderReading, SonarReading,
                             GenericReading, RobotConf, RobotGeo, RangeScannerConf, SensorGeo,
                             GenericConf, Res, Init, Drive, GetStartPoses, GetConf, GetGeo, Set>;

// One line (no line end needed; a trailing CR/LF is ignored) -> typed message.
// Unknown commands (MISSTA, ACT, ...) are an error "unknown command"; ParseLine sees them.
Result<Message> Decode(std::string_view line);
// The same from an already parsed line.
Result<Message> Decode(const ParsedLine& line);

// The layout Encode writes (dialect.h): UDK (USARSim for UDK-2013) or UT2004 (USARSim 3.x).
enum class Dialect { kUdk, kUt2004 };

// Layout differences by dialect (sources: PROTOCOL.md Part 2 §6-7, PROTOCOL-NOTES.md):
//   STA          UDK {Time} {Battery} {Type} {LightToggle} {LightIntensity} {FrontSteer 0} ..
//                UT2004 {Type} {Time} {FrontSteer} {RearSteer} .. {Battery} {View}
//   CONF Robot   UDK {Name} {Type} .. {MaxFrontSteer 0}; UT2004 {Type} {Name} .. 0.0000
//   CONF laser   UDK {Panning b}; UT2004 {Paning b} (the historic spelling)
//   sensor GEO   UDK flat {Name n} {Location l} {Orientation o}{Mount m}; UT2004 grouped
//                {Name n Location l Orientation o Mount m}
//   StartPoses   UDK one segment {tag x,y,z r,p,y tag ...}; UT2004 one {Name tag Location l
//                Orientation o} per pose
//   RFID, VictRFID, VictSensor (no such sensors in UDK): in the UDK dialect every {Location}
//                is followed by {Orientation 0,0,0}, as UDK's ObjectSensor reports objects
//                (UDK clients such as NIST's Iridium expect an Orientation with a Location);
//                UT2004 VictSensor {Status NoVictims} carries no {Name}.
struct EncodeOptions {
  int range_decimals = 4;  // laser ranges
  int decimals = 4;        // every other real
  int time_decimals = 4;   // {Time t}: UDK writes 4, UT2004 2 in STA and laser lines (MOAST)
  Dialect dialect = Dialect::kUdk;
  bool truncate = false;  // truncate toward zero (UnitsConverter.FloatString) instead of round
};

// Every Encode returns one line ending in "\r\n". Strings are sanitised (AppendSegment).
std::string Encode(const NfoBanner& m, const EncodeOptions& o = {});
std::string Encode(const NfoStartPoses& m, const EncodeOptions& o = {});
std::string Encode(const Sta& m, const EncodeOptions& o = {});
std::string Encode(const RangeScannerReading& m, const EncodeOptions& o = {});
std::string Encode(const OdometryReading& m, const EncodeOptions& o = {});
std::string Encode(const InsReading& m, const EncodeOptions& o = {});
std::string Encode(const GroundTruthReading& m, const EncodeOptions& o = {});
std::string Encode(const RfidReading& m, const EncodeOptions& o = {});
std::string Encode(const VictRfidReading& m, const EncodeOptions& o = {});
std::string Encode(const VictSensorReading& m, const EncodeOptions& o = {});
std::string Encode(const TouchReading& m, const EncodeOptions& o = {});
std::string Encode(const EncoderReading& m, const EncodeOptions& o = {});
std::string Encode(const SonarReading& m, const EncodeOptions& o = {});
std::string Encode(const GenericReading& m, const EncodeOptions& o = {});
std::string Encode(const RobotConf& m, const EncodeOptions& o = {});
std::string Encode(const RobotGeo& m, const EncodeOptions& o = {});
std::string Encode(const RangeScannerConf& m, const EncodeOptions& o = {});
std::string Encode(const SensorGeo& m, const EncodeOptions& o = {});
std::string Encode(const GenericConf& m, const EncodeOptions& o = {});
std::string Encode(const Res& m, const EncodeOptions& o = {});
std::string Encode(const Init& m, const EncodeOptions& o = {});
std::string Encode(const Drive& m, const EncodeOptions& o = {});
std::string Encode(const GetStartPoses& m, const EncodeOptions& o = {});
std::string Encode(const GetConf& m, const EncodeOptions& o = {});
std::string Encode(const GetGeo& m, const EncodeOptions& o = {});
std::string Encode(const Set& m, const EncodeOptions& o = {});
std::string Encode(const Message& m, const EncodeOptions& o = {});

// "SEN RangeScanner", "STA", "CONF Robot" ...: the name used in errors and logs.
std::string MessageName(const Message& m);

}  // namespace manifold::usarsim

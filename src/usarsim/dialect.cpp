#include "usarsim/dialect.h"

#include <type_traits>
#include <variant>

namespace manifold::usarsim {

std::string_view DialectName(Dialect dialect) {
  return dialect == Dialect::kUt2004 ? "ut2004" : "udk";
}

std::optional<Dialect> ParseDialect(std::string_view name) {
  if (EqualsIgnoreCase(name, "udk")) return Dialect::kUdk;
  if (EqualsIgnoreCase(name, "ut2004") || EqualsIgnoreCase(name, "ut")) return Dialect::kUt2004;
  return std::nullopt;
}

namespace {

EncodeOptions Format(Dialect dialect, int decimals, bool truncate = false, int time_decimals = 4) {
  EncodeOptions o;
  o.dialect = dialect;
  o.decimals = decimals;
  o.truncate = truncate;
  o.time_decimals = time_decimals;
  return o;
}

template <typename T>
EncodeOptions UdkFormat(const T&) {
  constexpr Dialect d = Dialect::kUdk;
  if constexpr (std::is_same_v<T, RangeScannerReading>) {
    EncodeOptions o = Format(d, 4, true);
    o.range_decimals = 2;  // RangeScanner.GetData: FloatString(range, 2)
    return o;
  }
  if constexpr (std::is_same_v<T, InsReading> || std::is_same_v<T, SensorGeo> ||
                std::is_same_v<T, RfidReading> || std::is_same_v<T, VictRfidReading> ||
                std::is_same_v<T, VictSensorReading>) {
    return Format(d, 2);  // string(vector)
  }
  if constexpr (std::is_same_v<T, GroundTruthReading>) return Format(d, 3, true);
  if constexpr (std::is_same_v<T, RobotConf> || std::is_same_v<T, RobotGeo> ||
                std::is_same_v<T, RangeScannerConf>) {
    return Format(d, 4, true);
  }
  return Format(d, 4);  // string(float): Time, odometry Pose, start poses
}

template <typename T>
EncodeOptions Ut2004Format(const T&) {
  constexpr Dialect d = Dialect::kUt2004;
  if constexpr (std::is_same_v<T, Sta> || std::is_same_v<T, Res>) return Format(d, 4, false, 2);
  if constexpr (std::is_same_v<T, RangeScannerReading>) return Format(d, 4, true, 2);
  if constexpr (std::is_same_v<T, NfoStartPoses> || std::is_same_v<T, InsReading> ||
                std::is_same_v<T, GroundTruthReading> || std::is_same_v<T, RfidReading> ||
                std::is_same_v<T, VictRfidReading> || std::is_same_v<T, VictSensorReading>) {
    return Format(d, 2);
  }
  if constexpr (std::is_same_v<T, RobotConf> || std::is_same_v<T, RobotGeo> ||
                std::is_same_v<T, RangeScannerConf> || std::is_same_v<T, SensorGeo>) {
    return Format(d, 4, true);
  }
  return Format(d, 4);
}

}  // namespace

EncodeOptions ServerFormat(Dialect dialect, const Message& message) {
  return std::visit(
      [dialect](const auto& m) {
        return dialect == Dialect::kUt2004 ? Ut2004Format(m) : UdkFormat(m);
      },
      message);
}

std::optional<Dialect> DialectEvidence(const Message& message) {
  if (const auto* sta = std::get_if<Sta>(&message)) {
    if (sta->view) return Dialect::kUt2004;
    if (sta->time_s && sta->battery_s) return Dialect::kUdk;
    return std::nullopt;
  }
  if (const auto* rfid = std::get_if<RfidReading>(&message)) {
    if (EqualsIgnoreCase(rfid->type, "RFIDTag")) return Dialect::kUt2004;
    return std::nullopt;
  }
  if (const auto* vict = std::get_if<VictSensorReading>(&message)) {
    if (vict->no_victims && vict->name.empty()) return Dialect::kUt2004;
  }
  return std::nullopt;
}

std::optional<Dialect> DialectDetector::Observe(const Message& message) {
  const std::optional<Dialect> evidence = DialectEvidence(message);
  if (evidence) {
    if (!dialect_) {
      dialect_ = evidence;
    } else if (*dialect_ != *evidence) {
      ++conflicts_;
    }
  }
  return dialect_;
}

}  // namespace manifold::usarsim

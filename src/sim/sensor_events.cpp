#include "sim/sensor_events.h"

namespace manifold::sim {

RobotHandle RobotOf(const SensorEvent& event) {
  return std::visit([](const auto& e) { return e.robot; }, event);
}

double TimeOf(const SensorEvent& event) {
  return std::visit([](const auto& e) { return e.time_s; }, event);
}

}  // namespace manifold::sim

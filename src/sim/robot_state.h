// Internal state of one simulated robot (not part of the public API).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "geometry/se2.h"
#include "sim/rng.h"
#include "sim/sensor_events.h"

namespace manifold::sim {

enum SensorKind : int {
  kStatusSensor,
  kLaserSensor,
  kOdometrySensor,
  kInsSensor,
  kGroundTruthSensor,
  kRfidSensor,
  kVictimSensor,
  kVictimPartsSensor,
  kSensorCount
};

struct RobotState {
  RobotHandle handle;
  std::string name;
  geometry::SE2 pose;  // world_T_robot, ground truth
  double left_rad_s = 0.0;
  double right_rad_s = 0.0;
  double spawn_time_s = 0.0;
  Rng rng;
  geometry::SE2 odom;  // spawn_T_robot as the wheels tell it
  geometry::SE2 ins;   // world_T_robot as the INS tells it
  double ins_yaw_bias_rad_s = 0.0;
  int tags_remaining = 0;
  std::array<double, kSensorCount> next_due_s{};
};

}  // namespace manifold::sim

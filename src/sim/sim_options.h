// Options of the simulator core: robot model, physics step, sensor rates, ranges and noise.
// Defaults follow docs PROTOCOL.md Part 1 (USARSim 3.x P2AT, UT2004-era sensors); config/sim.yaml
// and a world's optional `sim:` section override them (io/sim_config.h). A rate of 0 disables
// a sensor.
#pragma once

#include <cstdint>

namespace manifold::sim {

struct RobotOptions {
  double wheel_radius_m = 0.13;
  double wheel_separation_m = 0.4712;
  double max_wheel_spin_rad_s = 5.385;  // about 0.7 m/s
  double radius_m = 0.3;                // collision disc
  double battery_life_s = 1200.0;       // STA {Battery}; 0 = never runs down
};

struct StatusOptions {
  double rate_hz = 10.0;
};

struct LaserOptions {
  double rate_hz = 5.0;
  double fov_rad = 3.1415;
  double resolution_rad = 0.0174;  // beams: floor(fov / resolution) + 1
  double min_range_m = 0.1;
  double max_range_m = 20.0;    // no echo reads max_range_m
  double noise_sigma_m = 0.01;  // Gaussian range noise
  double mount_x_m = 0.144;     // laser in the robot frame (x forward, y left)
  double mount_y_m = 0.0;
  double mount_yaw_rad = 0.0;
};

struct OdometryOptions {
  double rate_hz = 10.0;
  // Wheel slip: each wheel's travel d gets Gaussian noise of variance slip_sigma^2 * |d|.
  double slip_sigma_sqrt_m = 0.01;
};

struct InsOptions {
  double rate_hz = 10.0;
  double translation_sigma_sqrt_m = 0.01;  // per sqrt(metre travelled)
  double yaw_sigma_sqrt_s = 0.002;         // yaw random walk per sqrt(second)
  double yaw_bias_sigma_rad_s = 0.0005;    // per-robot constant gyro bias, drawn at spawn
};

struct GroundTruthOptions {
  double rate_hz = 10.0;
};

struct RfidOptions {
  double rate_hz = 2.0;
  double range_m = 3.0;           // tags within this distance and in line of sight
  double location_sigma_m = 0.0;  // Gaussian noise on the relative location
};

struct VictimOptions {  // VictRFID, 2006 rules
  double rate_hz = 2.0;
  double range_m = 6.0;
  double fov_rad = 0.6981;  // 40 degree cone ahead
  double location_sigma_m = 0.0;
};

struct VictimPartsOptions {  // VictSensor, 2007+ rules
  bool enabled = false;
  double rate_hz = 2.0;
  double range_m = 6.0;
  double fov_rad = 0.6981;
  double noise_sigma_per_m = 0.05;  // noise sigma = this * distance
};

struct ReleaserOptions {
  int tags_per_robot = 20;
  // Released tags get ids from max(first_id, largest world tag id + 1) upwards.
  std::int64_t first_id = 10000;
};

struct SimOptions {
  double physics_step_s = 0.01;  // sim-time step; Step() sub-steps long steps into these
  RobotOptions robot;
  StatusOptions status;
  LaserOptions laser;
  OdometryOptions odometry;
  InsOptions ins;
  GroundTruthOptions ground_truth;
  RfidOptions rfid;
  VictimOptions victim;
  VictimPartsOptions victim_parts;
  ReleaserOptions releaser;

  // Number of laser beams: floor(fov / resolution) + 1.
  int LaserBeams() const;
};

}  // namespace manifold::sim

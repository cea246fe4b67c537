// Options of the simulator core: robot model, physics step, sensor rates, ranges and noise.
// Defaults follow docs PROTOCOL.md Part 1 (USARSim 3.x P2AT, UT2004-era sensors); config/sim.yaml
// and a world's optional `sim:` section override them (config/sim_config.h).
//
// Sensors as configured (USARBot.ini's AddParts): each sensor section says whether the robots
// carry it (`enabled`) and under which item name (`name`); a robot without a sensor sends none
// of its lines and gets no CONF/GEO for it. A rate of 0 also silences a sensor. The wire
// dialect and the server's connection limits are read from the same file (`dialect`,
// `server`), for sim/server.
#pragma once

#include <cstdint>
#include <string>

#include "usarsim/messages.h"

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

struct LaserOptions {  // SEN RangeScanner
  bool enabled = true;
  std::string name = "Scanner1";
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
  bool enabled = true;
  std::string name = "Odometry";
  double rate_hz = 10.0;
  // Wheel slip: each wheel's travel d gets Gaussian noise of variance slip_sigma^2 * |d|.
  double slip_sigma_sqrt_m = 0.01;
};

struct InsOptions {
  bool enabled = true;
  std::string name = "INS";
  double rate_hz = 10.0;
  double translation_sigma_sqrt_m = 0.01;  // per sqrt(metre travelled)
  double yaw_sigma_sqrt_s = 0.002;         // yaw random walk per sqrt(second)
  double yaw_bias_sigma_rad_s = 0.0005;    // per-robot constant gyro bias, drawn at spawn
};

struct GroundTruthOptions {
  bool enabled = true;
  std::string name = "GroundTruth";
  double rate_hz = 10.0;
};

struct RfidOptions {  // SEN RFID (RFIDTag in the UT2004 dialect)
  bool enabled = true;
  std::string name = "RFID";
  double rate_hz = 2.0;
  double range_m = 3.0;           // tags within this distance and in line of sight
  double location_sigma_m = 0.0;  // Gaussian noise on the relative location
};

struct VictimOptions {  // VictRFID, 2006 rules
  bool enabled = true;
  std::string name = "VictRFID";
  double rate_hz = 2.0;
  double range_m = 6.0;
  double fov_rad = 0.6981;  // 40 degree cone ahead
  double location_sigma_m = 0.0;
};

struct VictimPartsOptions {  // VictSensor, 2007+ rules
  bool enabled = false;
  std::string name = "VictSensor";
  double rate_hz = 2.0;
  double range_m = 6.0;
  double fov_rad = 0.6981;
  double noise_sigma_per_m = 0.05;  // noise sigma = this * distance
};

struct ReleaserOptions {
  int tags_per_robot = 20;
  // Released tags get ids from max(first_id, largest world tag id + 1) upwards.
  std::int64_t first_id = 10000;
  // The server adds a per-run base (sim/server/host_impl.h) so that a restarted world's
  // released tags cannot take the ids of an earlier run's.
  bool per_run_ids = true;
};

// For sim/server (the core ignores them): connection limits and the wire's habits.
struct ServerLimits {
  int max_connections = 64;       // UDK's BotServer MaxConnections; more are refused
  double idle_timeout_s = 120.0;  // wall seconds a connection may stay without a robot; 0 = ever
  bool write_per_line = false;    // one socket write per line, as USARSim's SendLine does
  // Sim seconds between INIT and the robot's existence. A real server spawns the bot on a
  // later tick and drops the commands that come before it (UDK's BotConnection serves DRIVE,
  // GETCONF, ... only once TheBot is set): a client that sends GETCONF right after INIT gets
  // no reply. 0 = INIT spawns at once.
  double spawn_delay_s = 0.0;
};

struct SimOptions {
  double physics_step_s = 0.01;  // sim-time step; Step() sub-steps long steps into these
  std::string dialect = "udk";  // what the server writes: udk | ut2004 (usarsim/dialect.h)
  ServerLimits server;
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
  // `dialect` as the codec's value (UDK for anything but "ut2004").
  usarsim::Dialect WireDialect() const;
};

}  // namespace manifold::sim

// The simulator core behind `manifold sim`: P2AT skid-steer robots moving in a static World,
// colliding with walls and each other, and producing USARSim 3.x sensor readings (PROTOCOL.md
// Part 1) at their own rates in simulation time. No sockets, threads or clocks: the caller
// advances time with Step(). Everything is in the REP-103 world frame; the server converts to
// the wire frame. With the same seed, commands and Step() sizes, the output is identical, and
// each robot's noise depends only on the seed and the robot's name.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/result.h"
#include "geometry/se2.h"
#include "sim/sensor_events.h"
#include "sim/sim_options.h"
#include "sim/world.h"

namespace manifold::sim {

// An RFID tag known to the simulation: placed in the world file or dropped by a robot.
struct TagInfo {
  std::int64_t id = 0;
  geometry::Point2 position;
  bool released = false;
  std::string released_by;  // robot name when released
};

struct ReleasedTag {
  std::int64_t id = 0;
  geometry::Point2 position;
  int remaining = 0;  // tags left in the robot's releaser
};

struct RobotInfo {
  RobotHandle handle;
  std::string name;
  geometry::SE2 world_T_robot;
  double left_rad_s = 0.0;  // current wheel spin commands
  double right_rad_s = 0.0;
  double battery_s = 0.0;
  int tags_remaining = 0;
};

class Simulation {
 public:
  Simulation(World world, SimOptions options, std::uint64_t seed);
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  // Adds a robot at a world pose. Fails when the name is empty or taken, or the robot's disc
  // would overlap a wall, the map's edge or another robot.
  Result<RobotHandle> Spawn(const std::string& name, const geometry::SE2& world_T_robot);
  // Adds a robot at a start pose by tag (case-insensitive); fails for an unknown tag too.
  Result<RobotHandle> SpawnAtStart(const std::string& name, const std::string& start_tag);
  // Removes a robot; unknown handles are ignored.
  void Remove(RobotHandle robot);

  // Sets the wheel spin speeds: rad/s, or percent of the maximum (-100..100) when normalized.
  // Values are clamped; NaN or inf is an error and leaves the command unchanged.
  Status Drive(RobotHandle robot, double left, double right, bool normalized);
  // Drops a new tag with a fresh unique id under the robot; fails when its releaser is empty.
  Result<ReleasedTag> ReleaseTag(RobotHandle robot);
  // SET {Type Odometry} {Opcode RESET}: odometry restarts from zero at the current pose.
  Status ResetOdometry(RobotHandle robot);
  // SET {Type INS} {Opcode POSE}: the INS estimate becomes this world pose and drifts on from
  // there.
  Status SetInsPose(RobotHandle robot, const geometry::SE2& world_T_robot);

  // Advances simulation time by dt_s in physics steps of at most options().physics_step_s and
  // appends every reading that fell due, in time order. dt_s <= 0 or non-finite does nothing.
  void Step(double dt_s, std::vector<SensorEvent>* out);

  double time_s() const;
  // Ground-truth pose, or nullopt for an unknown handle.
  std::optional<geometry::SE2> truth(RobotHandle robot) const;
  std::optional<RobotInfo> info(RobotHandle robot) const;
  // Handle of a robot by name, or nullopt.
  std::optional<RobotHandle> Find(const std::string& name) const;
  std::vector<RobotHandle> robots() const;  // in spawn order
  std::size_t robot_count() const;
  // Every tag: the world's, then the released ones in release order (for landmarks.csv).
  std::vector<TagInfo> tags() const;
  const World& world() const;
  const SimOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace manifold::sim

// Skid-steer kinematics and collision handling of the simulated robots: the unicycle model of
// a differential drive (v = r (wr + wl) / 2, w = r (wr - wl) / b; Siegwart and Nourbakhsh,
// "Introduction to Autonomous Mobile Robots", 2004, sec. 3.2), integrated exactly along arcs,
// with the robot's disc checked against the map and the other discs at every sub-step so that
// no speed or step size lets a robot pass through a wall.
#pragma once

#include <cstddef>
#include <vector>

#include "sim/robot_state.h"
#include "sim/sim_options.h"
#include "sim/world.h"

namespace manifold::sim {

// True when a robot disc at `centre` overlaps the map or any robot but `self`.
bool DiscBlocked(const OccupancyMap& map, const std::vector<RobotState>& robots, std::size_t self,
                 geometry::Point2 centre, double radius_m);

// Advances robots[i] by h seconds under its wheel commands: moves it as far as it can go
// without overlap (it stops at contact but still turns), then integrates its odometry and INS
// with their noise from the robot's own stream.
void MoveRobot(const OccupancyMap& map, const SimOptions& options, std::vector<RobotState>& robots,
               std::size_t i, double h, bool powered);

}  // namespace manifold::sim

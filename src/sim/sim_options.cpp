#include "sim/sim_options.h"

#include <cmath>

#include "usarsim/dialect.h"

namespace manifold::sim {

int SimOptions::LaserBeams() const {
  if (!(laser.resolution_rad > 0.0) || !(laser.fov_rad >= 0.0)) return 0;
  // A hair of slack so 3.1415 / 0.0174 style ratios that are whole numbers in decimal stay whole.
  return static_cast<int>(std::floor(laser.fov_rad / laser.resolution_rad + 1e-9)) + 1;
}

usarsim::Dialect SimOptions::WireDialect() const {
  return usarsim::ParseDialect(dialect).value_or(usarsim::Dialect::kUdk);
}

}  // namespace manifold::sim

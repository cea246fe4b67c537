#include "station/laser_reask.h"

namespace manifold::station {

bool LaserReask::Step(bool awaiting, double reading_s) {
  if (!awaiting) {
    waiting_ = false;
    asked_ = 0;
    return false;
  }
  // A clock that went back (a restarted server) starts the wait again too.
  if (!waiting_ || reading_s < since_s_) {
    waiting_ = true;
    asked_ = 0;
    since_s_ = reading_s;
    wait_s_ = options_.first_wait_s;
    next_s_ = reading_s + wait_s_;
    return false;
  }
  if (asked_ >= options_.max_asks || reading_s < next_s_) return false;
  ++asked_;
  wait_s_ *= options_.backoff;
  next_s_ = reading_s + wait_s_;
  return true;
}

}  // namespace manifold::station

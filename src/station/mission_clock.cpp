#include "station/mission_clock.h"

#include <chrono>
#include <thread>

namespace manifold::station {

namespace {

class SteadyClock final : public MissionClock {
 public:
  double NowS() const override {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
  void SleepS(double seconds_s) override {
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds_s));
  }
};

}  // namespace

MissionClock& SteadyMissionClock() {
  static SteadyClock clock;
  return clock;
}

}  // namespace manifold::station

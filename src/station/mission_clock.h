// The wall clock a mission runs on, injectable: the live station uses the steady clock; the
// tests of the mission's units pass a manual one, so that timeouts, reconnection delays and
// status periods are tested without waiting for wall time.
#pragma once

namespace manifold::station {

class MissionClock {
 public:
  virtual ~MissionClock() = default;
  // Seconds since an arbitrary, fixed epoch (monotonic).
  virtual double NowS() const = 0;
  // Waits (or, for a manual clock, advances) seconds_s.
  virtual void SleepS(double seconds_s) = 0;
};

// The steady clock (std::chrono::steady_clock) and a real sleep. Thread-safe.
MissionClock& SteadyMissionClock();

// A clock that moves only when told: SleepS advances it. For tests.
class ManualClock final : public MissionClock {
 public:
  explicit ManualClock(double start_s = 0.0) : now_s_(start_s) {}
  double NowS() const override { return now_s_; }
  void SleepS(double seconds_s) override { now_s_ += seconds_s; }
  void Advance(double seconds_s) { now_s_ += seconds_s; }

 private:
  double now_s_;
};

}  // namespace manifold::station

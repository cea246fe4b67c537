#include "sim/simulation.h"

#include <algorithm>
#include <cmath>

#include "sim/physics.h"
#include "sim/robot_state.h"
#include "sim/sensors.h"

namespace manifold::sim {

using geometry::SE2;

struct Simulation::Impl {
  World world;
  SimOptions options;
  std::uint64_t seed = 0;
  double time_s = 0.0;
  std::uint32_t next_handle = 1;
  std::int64_t next_tag_id = 0;
  std::vector<RobotState> robots;  // spawn order
  std::vector<TagInfo> tags;

  RobotState* Get(RobotHandle h) {
    for (RobotState& r : robots) {
      if (r.handle == h) return &r;
    }
    return nullptr;
  }
  const RobotState* Get(RobotHandle h) const { return const_cast<Impl*>(this)->Get(h); }
  double Battery(const RobotState& r) const {
    const double life = options.robot.battery_life_s;
    if (life <= 0.0) return 99999.0;
    return std::max(0.0, life - (time_s - r.spawn_time_s));
  }
  double Rate(int kind) const;
  void EmitDue(RobotState& r, std::size_t index, std::vector<SensorEvent>* out);
};

Simulation::Simulation(World world, SimOptions options, std::uint64_t seed)
    : impl_(std::make_unique<Impl>()) {
  impl_->world = std::move(world);
  impl_->options = options;
  impl_->seed = seed;
  std::int64_t max_id = -1;
  for (const RfidTag& t : impl_->world.rfid_tags) {
    impl_->tags.push_back({t.id, t.position, false, ""});
    max_id = std::max(max_id, t.id);
  }
  impl_->next_tag_id = std::max(options.releaser.first_id, max_id + 1);
}

Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

Result<RobotHandle> Simulation::Spawn(const std::string& name, const SE2& world_T_robot) {
  Impl& s = *impl_;
  const std::string where = "spawn " + name;
  if (name.empty()) return Error{"robot name is empty", "spawn"};
  if (Find(name)) return Error{"a robot with this name already exists", where};
  if (!std::isfinite(world_T_robot.x()) || !std::isfinite(world_T_robot.y()) ||
      !std::isfinite(world_T_robot.theta())) {
    return Error{"pose is not finite", where};
  }
  const geometry::Point2 p = world_T_robot.translation();
  if (!s.world.map.Inside(p.x, p.y)) return Error{"pose is outside the map", where};
  if (s.world.map.DiscCollides(p, s.options.robot.radius_m)) {
    return Error{"robot would overlap a wall", where};
  }
  if (DiscBlocked(s.world.map, s.robots, s.robots.size(), p, s.options.robot.radius_m)) {
    return Error{"robot would overlap another robot", where};
  }
  RobotState r;
  r.handle = RobotHandle{s.next_handle++};
  r.name = name;
  r.pose = world_T_robot;
  r.spawn_time_s = s.time_s;
  r.rng = Rng(RobotSeed(s.seed, name));
  r.ins = world_T_robot;
  r.ins_yaw_bias_rad_s = r.rng.Gaussian(s.options.ins.yaw_bias_sigma_rad_s);
  r.tags_remaining = s.options.releaser.tags_per_robot;
  r.next_due_s.fill(s.time_s);
  s.robots.push_back(std::move(r));
  return s.robots.back().handle;
}

Result<RobotHandle> Simulation::SpawnAtStart(const std::string& name, const std::string& tag) {
  const StartPose* start = impl_->world.FindStart(tag);
  if (start == nullptr) return Error{"unknown start tag '" + tag + "'", "spawn " + name};
  return Spawn(name, start->pose);
}

void Simulation::Remove(RobotHandle robot) {
  auto& rs = impl_->robots;
  rs.erase(
      std::remove_if(rs.begin(), rs.end(), [&](const RobotState& r) { return r.handle == robot; }),
      rs.end());
}

Status Simulation::Drive(RobotHandle robot, double left, double right, bool normalized) {
  RobotState* r = impl_->Get(robot);
  if (r == nullptr) return Error{"unknown robot", "drive"};
  if (!std::isfinite(left) || !std::isfinite(right)) {
    return Error{"wheel speed is NaN or infinite; command ignored", "drive " + r->name};
  }
  const double max = impl_->options.robot.max_wheel_spin_rad_s;
  auto spin = [&](double v) {
    return normalized ? std::clamp(v, -100.0, 100.0) * max / 100.0 : std::clamp(v, -max, max);
  };
  r->left_rad_s = spin(left);
  r->right_rad_s = spin(right);
  return OkStatus();
}

Result<ReleasedTag> Simulation::ReleaseTag(RobotHandle robot) {
  RobotState* r = impl_->Get(robot);
  if (r == nullptr) return Error{"unknown robot", "release tag"};
  if (r->tags_remaining <= 0) return Error{"RFIDReleaser is empty", "release tag " + r->name};
  --r->tags_remaining;
  const TagInfo tag{impl_->next_tag_id++, r->pose.translation(), true, r->name};
  impl_->tags.push_back(tag);
  return ReleasedTag{tag.id, tag.position, r->tags_remaining};
}

Status Simulation::ResetOdometry(RobotHandle robot) {
  RobotState* r = impl_->Get(robot);
  if (r == nullptr) return Error{"unknown robot", "reset odometry"};
  r->odom = SE2();
  return OkStatus();
}

Status Simulation::SetInsPose(RobotHandle robot, const SE2& world_T_robot) {
  RobotState* r = impl_->Get(robot);
  if (r == nullptr) return Error{"unknown robot", "set INS pose"};
  if (!std::isfinite(world_T_robot.x()) || !std::isfinite(world_T_robot.y()) ||
      !std::isfinite(world_T_robot.theta())) {
    return Error{"pose is not finite", "set INS pose " + r->name};
  }
  r->ins = world_T_robot;
  return OkStatus();
}

double Simulation::Impl::Rate(int kind) const {
  auto on = [](bool enabled, double rate_hz) { return enabled ? rate_hz : 0.0; };
  switch (kind) {
    case kStatusSensor:
      return options.status.rate_hz;
    case kLaserSensor:
      return on(options.laser.enabled, options.laser.rate_hz);
    case kOdometrySensor:
      return on(options.odometry.enabled, options.odometry.rate_hz);
    case kInsSensor:
      return on(options.ins.enabled, options.ins.rate_hz);
    case kGroundTruthSensor:
      return on(options.ground_truth.enabled, options.ground_truth.rate_hz);
    case kRfidSensor:
      return on(options.rfid.enabled, options.rfid.rate_hz);
    case kVictimSensor:
      return on(options.victim.enabled, options.victim.rate_hz);
    case kVictimPartsSensor:
      return options.victim_parts.enabled ? options.victim_parts.rate_hz : 0.0;
    default:
      return 0.0;
  }
}

void Simulation::Impl::EmitDue(RobotState& r, std::size_t index, std::vector<SensorEvent>* out) {
  const bool alive = Battery(r) > 0.0;
  for (int k = 0; k < kSensorCount; ++k) {
    const double rate = Rate(k);
    if (!(rate > 0.0) || time_s + 1e-9 < r.next_due_s[k]) continue;
    const double period = 1.0 / rate;
    while (r.next_due_s[k] <= time_s + 1e-9) r.next_due_s[k] += period;
    if (!alive && k != kStatusSensor) continue;  // a dead robot only reports its battery
    const RobotHandle h = r.handle;
    const double t = time_s;
    switch (k) {
      case kStatusSensor:
        out->push_back(StatusReading{h, t, Battery(r)});
        break;
      case kLaserSensor:
        out->push_back(LaserReading{h, t, SimulateLaser(world, options, robots, index, t, r.rng)});
        break;
      case kOdometrySensor:
        out->push_back(OdometryReading{h, t, r.odom});
        break;
      case kInsSensor:
        out->push_back(InsReading{h, t, r.ins});
        break;
      case kGroundTruthSensor:
        out->push_back(GroundTruthReading{h, t, r.pose});
        break;
      case kRfidSensor:
        out->push_back(RfidReading{h, t, SenseRfid(world, options.rfid, tags, r.pose, r.rng)});
        break;
      case kVictimSensor:
        out->push_back(VictimReading{h, t, SenseVictims(world, options.victim, r.pose, r.rng)});
        break;
      case kVictimPartsSensor:
        out->push_back(
            VictimPartsReading{h, t, SenseVictimParts(world, options.victim_parts, r.pose, r.rng)});
        break;
    }
  }
}

void Simulation::Step(double dt_s, std::vector<SensorEvent>* out) {
  Impl& s = *impl_;
  if (!std::isfinite(dt_s) || dt_s <= 0.0) return;
  const double step = s.options.physics_step_s > 0.0 ? s.options.physics_step_s : 0.01;
  const int n = std::max(1, static_cast<int>(std::ceil(dt_s / step - 1e-9)));
  const double h = dt_s / n;
  const double t0 = s.time_s;
  for (int k = 1; k <= n; ++k) {
    for (std::size_t i = 0; i < s.robots.size(); ++i) {
      const bool powered = s.Battery(s.robots[i]) > 0.0;
      MoveRobot(s.world.map, s.options, s.robots, i, h, powered);
    }
    s.time_s = k == n ? t0 + dt_s : t0 + k * h;
    if (out == nullptr) continue;
    for (std::size_t i = 0; i < s.robots.size(); ++i) s.EmitDue(s.robots[i], i, out);
  }
}

double Simulation::time_s() const { return impl_->time_s; }

std::optional<SE2> Simulation::truth(RobotHandle robot) const {
  const RobotState* r = impl_->Get(robot);
  if (r == nullptr) return std::nullopt;
  return r->pose;
}

std::optional<RobotInfo> Simulation::info(RobotHandle robot) const {
  const RobotState* r = impl_->Get(robot);
  if (r == nullptr) return std::nullopt;
  return RobotInfo{r->handle,          r->name,          r->pose, r->left_rad_s, r->right_rad_s,
                   impl_->Battery(*r), r->tags_remaining};
}

std::optional<RobotHandle> Simulation::Find(const std::string& name) const {
  for (const RobotState& r : impl_->robots) {
    if (r.name == name) return r.handle;
  }
  return std::nullopt;
}

std::vector<RobotHandle> Simulation::robots() const {
  std::vector<RobotHandle> out;
  for (const RobotState& r : impl_->robots) out.push_back(r.handle);
  return out;
}

std::size_t Simulation::robot_count() const { return impl_->robots.size(); }
std::vector<TagInfo> Simulation::tags() const { return impl_->tags; }
const World& Simulation::world() const { return impl_->world; }
const SimOptions& Simulation::options() const { return impl_->options; }

}  // namespace manifold::sim

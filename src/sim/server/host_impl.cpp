#include "sim/server/host_impl.h"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "usarsim/dialect.h"
#include "usarsim/frames.h"
#include "usarsim/numbers.h"

namespace manifold::sim::server {

namespace {

using usarsim::Dialect;
using usarsim::EqualsIgnoreCase;

// "USARBot.P2AT" -> "P2AT" for the two classes the simulator models (one body for both:
// PROTOCOL-NOTES.md), nullopt for any other class.
std::optional<std::string> RobotClass(const std::string& class_name) {
  for (const char* known : {"P2AT", "P3AT"}) {
    if (EqualsIgnoreCase(class_name, std::string("USARBot.") + known)) return std::string(known);
  }
  return std::nullopt;
}

template <typename T, typename V>
const T* As(const V& v) {
  return std::get_if<T>(&v);
}

// The raw value of a DRIVE flag, or nullopt when absent.
std::optional<std::string> Flag(const usarsim::ParsedLine& line, std::string_view key) {
  const usarsim::Segment* s = line.Find(key);
  if (s == nullptr) return std::nullopt;
  return s->value;
}

// SET {Type INS} {Opcode POSE} {Params x,y,z,r,p,y}: six reals in the wire frame.
std::optional<geometry::SE2> InsPose(const std::optional<std::string>& params) {
  if (!params) return std::nullopt;
  auto v = usarsim::ParseRealList(*params, 6);
  if (!v || v->size() != 6) return std::nullopt;
  return usarsim::WireToWorldSE2((*v)[0], (*v)[1], (*v)[5]);
}

SimOptions WithRunBase(SimOptions options, std::int64_t run_index) {
  if (options.releaser.per_run_ids && run_index > 0) {
    options.releaser.first_id += run_index * kTagIdsPerRun;
  }
  return options;
}

}  // namespace

SimHost::SimHost(World world, SimOptions options, std::uint64_t seed, HostOptions host_options)
    : sim_(std::move(world), WithRunBase(std::move(options), host_options.run_index), seed),
      options_(host_options) {
  std::int64_t next = sim_.options().releaser.first_id;
  for (const auto& tag : sim_.world().rfid_tags) next = std::max(next, tag.id + 1);
  first_released_id_ = next;
}

SimHost::Session& SimHost::SessionOf(ClientId client) {
  auto it = sessions_.find(client);
  if (it == sessions_.end()) {
    it = sessions_.emplace(client, Session{}).first;
    it->second.client = client;
    it->second.label = "client " + std::to_string(client);
    it->second.wire.options = &sim_.options();
  }
  return it->second;
}

bool SimHost::Alive(const Session& s) const {
  if (!s.robot) return false;
  const auto info = sim_.info(*s.robot);
  return info && info->battery_s > 0.0;
}

std::string SimHost::Connect(ClientId client) {
  SessionOf(client);
  return usarsim::Encode(
      usarsim::NfoBanner{"BotDeathMatch", sim_.world().name, options_.time_limit_min});
}

void SimHost::HandleLine(ClientId client, std::string_view line, std::string* reply) {
  Session& s = SessionOf(client);
  auto parsed = usarsim::ParseLine(line);
  Result<usarsim::Message> message =
      parsed ? usarsim::Decode(*parsed) : Result<usarsim::Message>(parsed.error());
  if (!message.ok()) {
    s.log.Warn(s.label, "ignored line (" + message.error().Message() + ")");
    return;
  }
  Dispatch(s, Received{std::move(*parsed), std::move(*message)}, reply);
}

void SimHost::Dispatch(Session& s, const Received& r, std::string* reply) {
  const usarsim::Message& m = r.message;
  if (const auto* init = As<usarsim::Init>(m)) return OnInit(s, *init);
  if (As<usarsim::GetStartPoses>(m)) {  // served with or without a robot
    reply->append(StartPosesLine());
    return;
  }
  const bool command = As<usarsim::Drive>(m) || As<usarsim::Set>(m) || As<usarsim::GetConf>(m) ||
                       As<usarsim::GetGeo>(m);
  if (!command) {
    s.log.Warn(s.label, "ignored " + usarsim::MessageName(m) + " (not a client command)");
    return;
  }
  if (!Alive(s)) {  // UDK's BotConnection and UT2004's KRobot drop them silently
    s.log.Warn(s.label, usarsim::MessageName(m) + " ignored: " +
                            (s.robot     ? "the battery is empty"
                             : s.pending ? "the robot does not exist yet (spawn_delay_s)"
                                         : "no robot yet (send INIT first)"));
    return;
  }
  if (const auto* drive = As<usarsim::Drive>(m)) return OnDrive(s, r.line, *drive);
  if (const auto* set = As<usarsim::Set>(m)) return OnSet(s, *set, reply);
  if (const auto* conf = As<usarsim::GetConf>(m)) {
    reply->append(ConfLine(conf->type, conf->name, s.wire));
  } else if (const auto* geo = As<usarsim::GetGeo>(m)) {
    reply->append(GeoLine(geo->type, geo->name, s.wire));
  }
}

void SimHost::OnInit(Session& s, const usarsim::Init& init) {
  if (s.robot || s.pending) {
    s.log.Warn(s.label, "INIT ignored: this connection already has robot '" +
                            (s.robot ? s.robot_name : s.pending->name) + "'");
    return;
  }
  const std::optional<std::string> robot_class = RobotClass(init.class_name);
  if (!robot_class) {
    s.log.Warn(s.label, "INIT ignored: unsupported ClassName '" + init.class_name +
                            "' (USARBot.P2AT or USARBot.P3AT)");
    return;
  }
  PendingSpawn spawn{init.name.empty() ? "Robot" + std::to_string(s.client) : init.name,
                     {},
                     *robot_class,
                     sim_.time_s() + sim_.options().server.spawn_delay_s};
  if (init.start) {
    const StartPose* start = sim_.world().FindStart(*init.start);
    if (start == nullptr) {
      // UDK would spawn the robot at the origin (ProcessInit keeps a zero location when no
      // PlayerStart matches); manifold refuses instead (PROTOCOL-NOTES.md).
      s.log.Warn(s.label, "INIT of '" + spawn.name + "' refused: unknown start tag '" +
                              *init.start +
                              "' (UDK would spawn it at the origin; manifold does not)");
      return;
    }
    spawn.world_T_robot = start->pose;
  } else if (init.location) {
    const usarsim::Vec3 rot = init.rotation.value_or(usarsim::Vec3{});
    spawn.world_T_robot = usarsim::WireToWorldSE2(init.location->x, init.location->y, rot.z);
  } else {
    s.log.Warn(s.label, "INIT ignored: needs {Start tag} or {Location x,y,z}");
    return;
  }
  if (sim_.options().server.spawn_delay_s > 0.0) {
    s.pending = std::move(spawn);  // Step() spawns it when due
    return;
  }
  SpawnNow(s, spawn);
}

void SimHost::SpawnNow(Session& s, const PendingSpawn& spawn) {
  const Result<RobotHandle> robot = sim_.Spawn(spawn.name, spawn.world_T_robot);
  if (!robot.ok()) {
    s.log.Warn(s.label, "INIT of '" + spawn.name + "' failed: " + robot.error().Message());
    return;
  }
  s.robot = *robot;
  s.robot_name = spawn.name;
  s.label = spawn.name;
  s.wire.robot_class = spawn.robot_class;
  names_[robot->value] = spawn.name;
  owners_[robot->value] = s.client;
  spdlog::info("sim server: spawned robot '{}' ({}) at sim time {:.2f} s", spawn.name,
               spawn.robot_class, sim_.time_s());
}

void SimHost::SpawnDue() {
  for (auto& [client, s] : sessions_) {
    if (!s.pending || s.pending->due_s > sim_.time_s() + 1e-9) continue;
    const PendingSpawn spawn = std::move(*s.pending);
    s.pending.reset();
    SpawnNow(s, spawn);
  }
}

bool SimHost::Spawned(ClientId client) const {
  const auto it = sessions_.find(client);
  return it != sessions_.end() && (it->second.robot || it->second.pending);
}

void SimHost::OnDrive(Session& s, const usarsim::ParsedLine& line, const usarsim::Drive& drive) {
  const bool udk = sim_.options().WireDialect() == Dialect::kUdk;
  // UDK: `value == "true"` (case-sensitive) and Normalized is kept until changed.
  auto flag = [&](std::string_view key, bool current, bool keep) {
    const std::optional<std::string> raw = Flag(line, key);
    if (!raw) return keep ? current : false;
    if (!udk) return EqualsIgnoreCase(*raw, "true");
    if (*raw != "true" && EqualsIgnoreCase(*raw, "true")) {
      s.log.Warn(s.label, "DRIVE {" + std::string(key) + " " + *raw +
                              "} reads as false: UDK takes only lower-case \"true\"");
    }
    return *raw == "true";
  };
  s.normalized = flag("Normalized", s.normalized, udk);
  if (Flag(line, "Light")) s.wire.light = flag("Light", s.wire.light, true);
  const Status status = sim_.Drive(*s.robot, drive.left, drive.right, s.normalized);
  if (!status.ok()) s.log.Warn(s.label, "DRIVE ignored: " + status.error().Message());
}

std::string SimHost::Res(const std::string& type, const std::string& name, bool ok) const {
  const usarsim::Message res = usarsim::Res{sim_.time_s(), type, name, ok ? "OK" : "Failed", {}};
  return usarsim::Encode(res, usarsim::ServerFormat(sim_.options().WireDialect(), res));
}

// UDK answers no SET (BotConnection discards Item.Set's result); UT2004 answers each with RES.
// The RFIDReleaser (not in UDK) answers with RES in both dialects.
void SimHost::OnSet(Session& s, const usarsim::Set& set, std::string* reply) {
  const bool udk = sim_.options().WireDialect() == Dialect::kUdk;
  if (EqualsIgnoreCase(set.type, "RFIDReleaser") && EqualsIgnoreCase(set.opcode, "Release")) {
    return OnRelease(s, set, reply);
  }
  const SimOptions& o = sim_.options();
  std::optional<Status> done;
  if (EqualsIgnoreCase(set.type, "Odometry") && o.odometry.enabled &&
      EqualsIgnoreCase(set.opcode, "RESET")) {
    done = sim_.ResetOdometry(*s.robot);
  } else if (EqualsIgnoreCase(set.type, "INS") && o.ins.enabled &&
             EqualsIgnoreCase(set.opcode, "POSE")) {
    const auto pose = InsPose(set.params);
    done = pose ? sim_.SetInsPose(*s.robot, *pose)
                : Status(Error{"Params must be x,y,z,roll,pitch,yaw", "SET INS POSE"});
  }
  if (!done || !done->ok()) {
    s.log.Warn(s.label, "SET {Type " + set.type + "} {Opcode " + set.opcode + "} " +
                            (done ? "failed: " + done->error().Message() : "not supported"));
  }
  if (!udk) reply->append(Res(set.type, set.name, done && done->ok()));
}

void SimHost::OnRelease(Session& s, const usarsim::Set& set, std::string* reply) {
  const Result<ReleasedTag> tag = sim_.ReleaseTag(*s.robot);
  if (tag.ok()) {
    spdlog::info("sim server: '{}' released tag {} at ({:.2f}, {:.2f}), {} left", s.robot_name,
                 tag->id, tag->position.x, tag->position.y, tag->remaining);
  } else {
    s.log.Warn(s.label, "RFIDReleaser: " + tag.error().Message());
  }
  reply->append(Res("RFIDReleaser", set.name.empty() ? "Gun" : set.name, tag.ok()));
}

std::string SimHost::StartPosesLine() const {
  usarsim::NfoStartPoses nfo;
  for (const auto& start : sim_.world().start_poses) {
    usarsim::Pose3 wire = usarsim::WorldSE2ToWire(start.pose);
    wire.location.z = -start.z_m;  // the PlayerStart's height, z down
    nfo.poses.push_back({start.tag, wire.location, wire.orientation});
  }
  const usarsim::Message m = nfo;
  return usarsim::Encode(m, usarsim::ServerFormat(sim_.options().WireDialect(), m));
}

void SimHost::Disconnect(ClientId client) {
  const auto it = sessions_.find(client);
  if (it == sessions_.end()) return;
  if (it->second.robot) {
    const RobotHandle robot = *it->second.robot;
    spdlog::info("sim server: robot '{}' removed (connection closed)", it->second.robot_name);
    sim_.Remove(robot);
    owners_.erase(robot.value);
    names_.erase(robot.value);
  }
  sessions_.erase(it);
}

std::vector<ClientId> SimHost::ClientsOfRobot(const std::string& name) const {
  std::vector<ClientId> clients;
  for (const auto& [client, session] : sessions_) {
    if (session.robot && session.robot_name == name) clients.push_back(client);
  }
  return clients;
}

void SimHost::Step(double dt_s, std::vector<ClientOutput>* outputs) {
  SpawnDue();
  events_.clear();
  sim_.Step(dt_s, &events_);
  const std::size_t first = outputs->size();
  for (const SensorEvent& event : events_) {
    const std::uint32_t robot = sim::RobotOf(event).value;
    const auto owner = owners_.find(robot);
    if (owner == owners_.end()) continue;
    if (const auto* laser = std::get_if<LaserReading>(&event)) {
      if (const auto pose = sim_.truth(laser->robot)) {
        truth_.AddPose(names_[robot], laser->time_s, *pose);
      }
    }
    if (const auto* victims = std::get_if<VictimReading>(&event)) {
      if (const auto pose = sim_.truth(victims->robot)) {
        truth_.AddVictimSensorPose(names_[robot], victims->time_s, *pose);
      }
    }
    if (const auto* parts = std::get_if<VictimPartsReading>(&event)) {
      if (const auto pose = sim_.truth(parts->robot)) {
        truth_.AddVictimSensorPose(names_[robot], parts->time_s, *pose);
      }
    }
    // Lines of one client go into one buffer per call; few robots, so a linear search.
    ClientOutput* target = nullptr;
    for (std::size_t i = first; i < outputs->size(); ++i) {
      if ((*outputs)[i].client == owner->second) target = &(*outputs)[i];
    }
    if (target == nullptr) target = &outputs->emplace_back(ClientOutput{owner->second, {}});
    AppendEvent(event, sessions_.at(owner->second).wire, &target->bytes);
  }
}

std::optional<RobotHandle> SimHost::RobotOf(ClientId client) const {
  const auto it = sessions_.find(client);
  if (it == sessions_.end()) return std::nullopt;
  return it->second.robot;
}

Truth SimHost::truth() const {
  return {truth_.trajectories(), sim_.tags(), sim_.world().victims, truth_.victim_sensor_poses()};
}

}  // namespace manifold::sim::server

#include "sim/server/host_impl.h"

#include <spdlog/spdlog.h>

#include <type_traits>

#include "usarsim/frames.h"

namespace manifold::sim::server {

namespace {

using usarsim::EqualsIgnoreCase;

bool KnownRobotClass(const std::string& class_name) {
  return EqualsIgnoreCase(class_name, "USARBot.P2AT") ||
         EqualsIgnoreCase(class_name, "USARBot.P3AT");
}

template <typename T, typename V>
const T* As(const V& v) {
  return std::get_if<T>(&v);
}

}  // namespace

SimHost::SimHost(World world, SimOptions options, std::uint64_t seed, HostOptions host_options)
    : sim_(std::move(world), std::move(options), seed), options_(std::move(host_options)) {}

SimHost::Session& SimHost::SessionOf(ClientId client) {
  auto it = sessions_.find(client);
  if (it == sessions_.end()) {
    it = sessions_.emplace(client, Session{}).first;
    it->second.client = client;
    it->second.label = "client " + std::to_string(client);
  }
  return it->second;
}

std::string SimHost::Connect(ClientId client) {
  SessionOf(client);
  return usarsim::Encode(
      usarsim::NfoBanner{"BotDeathMatch", sim_.world().name, options_.time_limit_min},
      options_.encode);
}

void SimHost::HandleLine(ClientId client, std::string_view line, std::string* reply) {
  Session& s = SessionOf(client);
  const Result<usarsim::Message> message = usarsim::Decode(line);
  if (!message.ok()) {
    s.log.Warn(s.label, "ignored line (" + message.error().Message() + ")");
    return;
  }
  Dispatch(s, *message, reply);
}

void SimHost::Dispatch(Session& s, const usarsim::Message& m, std::string* reply) {
  if (const auto* init = As<usarsim::Init>(m)) return OnInit(s, *init);
  if (const auto* drive = As<usarsim::Drive>(m)) return OnDrive(s, *drive);
  if (const auto* set = As<usarsim::Set>(m)) return OnSet(s, *set, reply);
  if (const auto* conf = As<usarsim::GetConf>(m)) return OnGetConf(*conf, reply);
  if (const auto* geo = As<usarsim::GetGeo>(m)) return OnGetGeo(*geo, reply);
  if (As<usarsim::GetStartPoses>(m)) {
    reply->append(StartPosesLine());
    return;
  }
  s.log.Warn(s.label, "ignored " + usarsim::MessageName(m) + " (not a client command)");
}

void SimHost::OnInit(Session& s, const usarsim::Init& init) {
  if (s.robot) {
    s.log.Warn(s.label, "INIT ignored: this connection already has robot '" + s.robot_name + "'");
    return;
  }
  if (!KnownRobotClass(init.class_name)) {
    s.log.Warn(s.label, "INIT ignored: unsupported ClassName '" + init.class_name +
                            "' (USARBot.P2AT or USARBot.P3AT)");
    return;
  }
  std::string name = init.name;
  if (name.empty()) name = "Robot" + std::to_string(s.client);
  Result<RobotHandle> robot = Error{"INIT needs {Start tag} or {Location x,y,z}", "INIT"};
  if (init.start) {
    robot = sim_.SpawnAtStart(name, *init.start);
  } else if (init.location) {
    const usarsim::Vec3 rot = init.rotation.value_or(usarsim::Vec3{});
    robot = sim_.Spawn(name, usarsim::WireToWorldSE2(init.location->x, init.location->y, rot.z));
  }
  if (!robot.ok()) {
    s.log.Warn(s.label, "INIT of '" + name + "' failed: " + robot.error().Message());
    return;
  }
  s.robot = *robot;
  s.robot_name = name;
  s.label = name;
  names_[robot->value] = name;
  owners_[robot->value] = s.client;
  spdlog::info("sim server: spawned robot '{}' at sim time {:.2f} s", name, sim_.time_s());
}

void SimHost::OnDrive(Session& s, const usarsim::Drive& drive) {
  if (!s.robot) {
    s.log.Warn(s.label, "DRIVE ignored: no robot yet (send INIT first)");
    return;
  }
  const Status status =
      sim_.Drive(*s.robot, drive.left, drive.right, drive.normalized.value_or(false));
  if (!status.ok()) s.log.Warn(s.label, "DRIVE ignored: " + status.error().Message());
}

void SimHost::OnSet(Session& s, const usarsim::Set& set, std::string* reply) {
  if (!EqualsIgnoreCase(set.type, "RFIDReleaser") || !EqualsIgnoreCase(set.opcode, "Release")) {
    s.log.Warn(s.label, "SET {Type " + set.type + "} {Opcode " + set.opcode + "} not supported");
    return;
  }
  usarsim::Res res{
      sim_.time_s(), "RFIDReleaser", set.name.empty() ? "Gun" : set.name, "Failed", {}};
  if (!s.robot) {
    s.log.Warn(s.label, "RFIDReleaser: no robot yet");
  } else if (const Result<ReleasedTag> tag = sim_.ReleaseTag(*s.robot); tag.ok()) {
    res.status = "OK";
    spdlog::info("sim server: '{}' released tag {} at ({:.2f}, {:.2f}), {} left", s.robot_name,
                 tag->id, tag->position.x, tag->position.y, tag->remaining);
  } else {
    s.log.Warn(s.label, "RFIDReleaser: " + tag.error().Message());
  }
  reply->append(usarsim::Encode(res, options_.encode));
}

void SimHost::OnGetConf(const usarsim::GetConf& get, std::string* reply) const {
  reply->append(ConfLine(get.type, get.name, sim_.options(),
                         WireNames{options_.laser_name, options_.robot_model}, options_.encode));
}

void SimHost::OnGetGeo(const usarsim::GetGeo& get, std::string* reply) const {
  reply->append(GeoLine(get.type, get.name, sim_.options(),
                        WireNames{options_.laser_name, options_.robot_model}, options_.encode));
}

std::string SimHost::StartPosesLine() const {
  usarsim::NfoStartPoses nfo;
  for (const auto& start : sim_.world().start_poses) {
    const usarsim::Pose3 wire = usarsim::WorldSE2ToWire(start.pose);
    nfo.poses.push_back({start.tag, wire.location, wire.orientation});
  }
  return usarsim::Encode(nfo, options_.encode);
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
  events_.clear();
  sim_.Step(dt_s, &events_);
  const WireNames names{options_.laser_name, options_.robot_model};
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
    // Lines of one client go into one buffer per call; few robots, so a linear search.
    ClientOutput* target = nullptr;
    for (std::size_t i = first; i < outputs->size(); ++i) {
      if ((*outputs)[i].client == owner->second) target = &(*outputs)[i];
    }
    if (target == nullptr) target = &outputs->emplace_back(ClientOutput{owner->second, {}});
    AppendEvent(event, sim_.options(), names, options_.encode, &target->bytes);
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

#include "hostile_server.h"

#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

namespace manifold::testing {

namespace {

double SteadyS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string Fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

bool StartsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// The distance from (x0, y0) along `angle` to the room's walls.
double RoomRange(double x0, double y0, double angle) {
  constexpr double kMinX = -2.5, kMaxX = 3.5, kMinY = -2.0, kMaxY = 2.5;
  const double c = std::cos(angle), s = std::sin(angle);
  double t = std::numeric_limits<double>::infinity();
  if (c > 1e-12) t = std::min(t, (kMaxX - x0) / c);
  if (c < -1e-12) t = std::min(t, (kMinX - x0) / c);
  if (s > 1e-12) t = std::min(t, (kMaxY - y0) / s);
  if (s < -1e-12) t = std::min(t, (kMinY - y0) / s);
  return t;
}

}  // namespace

HostileServer::HostileServer(HostileOptions options) : options_(std::move(options)) {
  t0_s_ = SteadyS();
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
  const int one = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      ::listen(listen_fd_, 8) != 0) {
    ::close(listen_fd_);
    listen_fd_ = -1;
    return;
  }
  socklen_t len = sizeof a;
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
  accept_thread_ = std::thread([this] { AcceptLoop(); });
}

void HostileServer::Stop() {
  stop_ = true;
  if (accept_thread_.joinable()) accept_thread_.join();
  std::vector<std::thread> threads;
  {
    std::lock_guard lock(mu_);
    threads.swap(connections_);
  }
  for (auto& t : threads) t.join();
  if (listen_fd_ >= 0) ::close(listen_fd_);
  listen_fd_ = -1;
}

double HostileServer::NowS() const { return SteadyS() - t0_s_; }

std::vector<ReceivedLine> HostileServer::Received() const {
  std::lock_guard lock(mu_);
  return received_;
}

double HostileServer::FirstInitS() const {
  std::lock_guard lock(mu_);
  return first_init_s_;
}

std::vector<double> HostileServer::GoodScanTimes() const {
  std::lock_guard lock(mu_);
  return good_scans_s_;
}

void HostileServer::AcceptLoop() {
  while (!stop_) {
    pollfd p{listen_fd_, POLLIN, 0};
    if (::poll(&p, 1, 20) <= 0) continue;
    const int fd = ::accept(listen_fd_, nullptr, nullptr);
    if (fd < 0) continue;
    // A send that cannot go on for 2 s (a station that stopped reading) ends the connection.
    timeval tv{2, 0};
    ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
    std::lock_guard lock(mu_);
    connections_.emplace_back([this, fd] { Serve(fd); });
  }
}

void HostileServer::Note(const std::string& line) {
  std::lock_guard lock(mu_);
  received_.push_back({NowS(), line});
  if (StartsWith(line, "INIT") && first_init_s_ < 0.0) first_init_s_ = NowS();
}

bool HostileServer::SendLine(int fd, const std::string& line) {
  const std::string data = line + "\r\n";
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::send(fd, data.data() + done, data.size() - done, MSG_NOSIGNAL);
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  bytes_sent_ += data.size();
  return true;
}

bool HostileServer::OnLines(int fd, std::string& buffer, bool& spawned) {
  std::size_t start = 0;
  for (std::size_t end; (end = buffer.find('\n', start)) != std::string::npos; start = end + 1) {
    std::string line = buffer.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    Note(line);
    std::vector<std::string> replies;
    if (StartsWith(line, "GETSTARTPOSES")) {
      replies = {"NFO {Gametype BotDeathMatch} {Level Hostile} {TimeLimit 0}",
                 options_.start_poses};
    } else if (StartsWith(line, "INIT")) {
      spawned = true;
    } else if (StartsWith(line, "GETCONF {Type RangeScanner}")) {
      replies = {options_.laser_conf};
    } else if (StartsWith(line, "GETGEO {Type RangeScanner}")) {
      replies = {options_.laser_geo};
    }
    for (const auto& r : replies) {
      if (!r.empty() && !SendLine(fd, r)) return false;
    }
  }
  buffer.erase(0, start);
  return true;
}

void HostileServer::Serve(int fd) {
  std::string buffer;
  bool spawned = false;
  int tick = 0;
  double next_tick_s = NowS();
  std::vector<ScriptLine> lines;
  while (!stop_) {
    const double wait_s = std::max(0.0, next_tick_s - NowS());
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(wait_s * 1000.0) + 1);
    if (ready > 0) {
      char chunk[4096];
      const ssize_t n = ::recv(fd, chunk, sizeof chunk, 0);
      if (n <= 0) break;  // the station closed the connection
      buffer.append(chunk, static_cast<std::size_t>(n));
      if (!OnLines(fd, buffer, spawned)) break;
    }
    if (NowS() < next_tick_s) continue;
    next_tick_s += options_.tick_wall_s;
    if (!spawned || !options_.script) continue;
    lines.clear();
    options_.script(tick, options_.first_sim_s + tick * options_.tick_sim_s, lines);
    ++tick;
    bool ok = true;
    for (const auto& l : lines) {
      if (!(ok = SendLine(fd, l.text))) break;
      if (l.good_scan) {
        std::lock_guard lock(mu_);
        good_scans_s_.push_back(NowS());
      }
    }
    if (!ok) break;
  }
  ::close(fd);
}

std::string StaLine(double sim_s) {
  return "STA {Time " + Fixed(sim_s, 4) +
         "} {Battery 1199} {Type GroundVehicle} {LightToggle False} {LightIntensity 100} "
         "{FrontSteer 0} {RearSteer 0}";
}

std::string OdometryLine(double sim_s, double x_m, double y_m) {
  return "SEN {Time " + Fixed(sim_s, 4) + "} {Type Odometry} {Name Odometry} {Pose " +
         Fixed(x_m, 4) + "," + Fixed(y_m, 4) + ",0.0000}";
}

std::string LaserLine(double sim_s, const std::string& resolution, const std::string& fov,
                      const std::string& ranges) {
  return "SEN {Time " + Fixed(sim_s, 4) + "} {Type RangeScanner} {Name Scanner1} {Resolution " +
         resolution + "} {FOV " + fov + "} {Range " + ranges + "}";
}

std::string RoomRanges(double resolution_rad, double fov_rad) {
  const int beams = static_cast<int>(std::floor(fov_rad / resolution_rad + 1e-9)) + 1;
  std::string ranges;
  ranges.reserve(static_cast<std::size_t>(beams) * 5);
  for (int i = 0; i < beams; ++i) {
    const double a = -fov_rad / 2.0 + i * resolution_rad;
    ranges += (i > 0 ? "," : "") + Fixed(RoomRange(0.14, 0.0, a), 2);
  }
  return ranges;
}

std::string RoomLaserLine(double sim_s) {
  return LaserLine(sim_s, "0.0174", "3.1415", RoomRanges(0.0174, 3.1415));
}

void GoodTick(int tick, double sim_s, std::vector<ScriptLine>& out) {
  out.push_back({StaLine(sim_s)});
  if (tick % 2 == 0) out.push_back({RoomLaserLine(sim_s), true});
  out.push_back({OdometryLine(sim_s)});
}

}  // namespace manifold::testing

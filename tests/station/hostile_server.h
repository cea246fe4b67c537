// The fault suite's scripted fake server (issue 13): a loopback TCP server that speaks just
// enough of the USARSim protocol to start a mission (NFO StartPoses, the laser's CONF and GEO)
// and, from the first INIT of a connection on, plays a script of lines per tick, hostile or
// not. It records every line the station sent with its wall time, and the wall time of the
// last scan the script marked good, so that a test can tell whether the station stopped a robot
// in time. Tests only; one thread for accepting and one per connection, stopped by Stop().
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace manifold::testing {

struct ScriptLine {
  std::string text;
  bool good_scan = false;  // a laser line the station should accept
};

// The lines of tick `tick` (0 at the first INIT), at server time `sim_s`.
using HostileScript = std::function<void(int tick, double sim_s, std::vector<ScriptLine>& out)>;

struct HostileOptions {
  // Replies; an empty one is not sent.
  std::string start_poses = "NFO {StartPoses 1} {Start1 0.0000,0.0000,0.0000 0.0000,0.0000,0.0000}";
  std::string laser_conf =
      "CONF {Type RangeScanner} {Name Scanner1} {MaxRange 20.0000} {MinRange 0.1000} "
      "{Resolution 0.0174} {Fov 3.1415} {Panning True} {Tilting False}";
  std::string laser_geo =
      "GEO {Type RangeScanner} {Name Scanner1} {Location 0.14,0.00,-0.20} "
      "{Orientation 0.00,0.00,0.00}{Mount P2AT}";
  double tick_wall_s = 0.05;  // wall seconds between ticks
  double tick_sim_s = 0.1;    // server time per tick
  double first_sim_s = 10.0;  // server time of tick 0
  HostileScript script;       // none: silent after INIT
};

struct ReceivedLine {
  double wall_s = 0.0;  // since the server started
  std::string line;
};

class HostileServer {
 public:
  explicit HostileServer(HostileOptions options);  // listening on 127.0.0.1, any free port
  ~HostileServer() { Stop(); }
  HostileServer(const HostileServer&) = delete;
  HostileServer& operator=(const HostileServer&) = delete;

  void Stop();  // closes every connection, joins the threads
  std::uint16_t port() const { return port_; }
  double NowS() const;
  std::vector<ReceivedLine> Received() const;
  double FirstInitS() const;  // wall s of the first INIT received; -1: none
  // Wall s at which each good scan was sent, in order.
  std::vector<double> GoodScanTimes() const;
  std::size_t bytes_sent() const { return bytes_sent_.load(); }

 private:
  void AcceptLoop();
  void Serve(int fd);
  // Handles the complete lines of `buffer` (keeps a partial last one); false: stop serving.
  bool OnLines(int fd, std::string& buffer, bool& spawned);
  bool SendLine(int fd, const std::string& line);
  void Note(const std::string& line);

  HostileOptions options_;
  int listen_fd_ = -1;
  std::uint16_t port_ = 0;
  double t0_s_ = 0.0;
  std::atomic<bool> stop_{false};
  std::atomic<std::size_t> bytes_sent_{0};
  std::thread accept_thread_;
  mutable std::mutex mu_;
  std::vector<std::thread> connections_;
  std::vector<ReceivedLine> received_;
  double first_init_s_ = -1.0;
  std::vector<double> good_scans_s_;
};

// Lines a well-behaved server sends, for scripts: the robot stands still at the origin of a
// 6 x 4.5 m room (x in [-2.5, 3.5], y in [-2, 2.5]).
std::string StaLine(double sim_s);
std::string OdometryLine(double sim_s, double x_m = 0.0, double y_m = 0.0);
// The room's ranges seen from the laser 0.14 m ahead of the robot, floor(fov / resolution) + 1
// beams, each with 2 decimals.
std::string RoomRanges(double resolution_rad, double fov_rad);
// A laser line of these ranges (Resolution and FOV printed as given).
std::string LaserLine(double sim_s, const std::string& resolution, const std::string& fov,
                      const std::string& ranges);
// The room as our simulator's default laser sees it: 181 beams, Resolution 0.0174, FOV 3.1415.
std::string RoomLaserLine(double sim_s);
// A healthy tick: STA and odometry, and the room's laser every other tick (5 Hz of server time
// at 0.1 s a tick).
void GoodTick(int tick, double sim_s, std::vector<ScriptLine>& out);

}  // namespace manifold::testing

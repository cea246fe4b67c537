// libFuzzer target for the station's intake: protocol lines -> station::StreamDecoder (with its
// ReadingValidator) -> the events replay and the live station feed -> station::RobotTracks, one
// per robot, each running a slam::RobotSlam on one shared graph::Graph. The same path as a
// session log's replay (station/scan_source.cpp, station/replay.cpp) without the file.
//
// Input: lines split at '\n'. The first byte of a line picks its robot (bit 0: "A" or "B") and
// its direction (bit 1: sent by the station, else received); the rest is the protocol line. A
// received line that only a client sends is skipped, as the session source does; a line whose
// first byte is '!' flushes the decoder (a robot's session ending). At the end the decoder is
// flushed and every track finished. Sanitizers catch memory and UB errors; the properties
// below abort on logic errors:
//   - a refused or undecodable line is an Error with a message, and yields nothing;
//   - every scan the decoder hands out is what the validator promised (at most 8192 beams, a
//     finite time, finite ranges, a finite mount within a few metres, finite odometry/start);
//   - the SLAM's estimate stays finite, and the graph's nodes are finite.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_checks.h"
#include "config/slam_config.h"
#include "graph/graph.h"
#include "graph/graph_data.h"
#include "station/reading_validator.h"
#include "station/robot_tracks.h"
#include "station/stream_decoder.h"
#include "usarsim/messages.h"

namespace {

using namespace manifold;

using fuzz::Check;
using fuzz::Finite;

void CheckScan(const station::ScanInput& in) {
  Check(in.scan != nullptr);
  const scan::LaserScan& s = *in.scan;
  const station::ReadingLimits limits;
  Check(s.ranges_m.size() <= limits.max_beams);
  Check(std::isfinite(s.timestamp_s) && std::isfinite(s.angle_min_rad) &&
        std::isfinite(s.angle_increment_rad) && std::isfinite(s.range_max_m));
  for (float r : s.ranges_m) Check(std::isfinite(r));
  Check(Finite(s.robot_T_laser));
  Check(s.robot_T_laser.translation().Norm() <= limits.max_mount_offset_m + 1e-9);
  if (in.odom_T_robot) Check(Finite(*in.odom_T_robot));
  if (in.world_T_start) Check(Finite(*in.world_T_start));
}

struct Intake {
  graph::Graph graph;
  station::StreamDecoder decoder;
  std::map<std::string, std::unique_ptr<station::RobotTracks>> robots;
  slam::SlamOptions options = config::DefaultSlamConfig().slam;

  station::RobotTracks& TracksOf(const std::string& name) {
    auto& slot = robots[name];
    if (!slot) {
      slot = std::make_unique<station::RobotTracks>(
          RobotId{static_cast<std::uint32_t>(robots.size() - 1)}, name, &graph, options);
    }
    return *slot;
  }

  void Consume(std::vector<station::StreamInput>& decoded) {
    for (const auto& e : decoded) {
      if (const auto* scan = std::get_if<station::ScanInput>(&e)) CheckScan(*scan);
      station::RobotTracks& tracks = TracksOf(station::RobotOf(e));
      (void)tracks.OnInput(e);
      Check(Finite(tracks.world_T_robot()));
    }
    decoded.clear();
  }

  void OnLine(std::string_view line) {
    std::vector<station::StreamInput> decoded;
    if (line.empty()) return;
    if (line[0] == '!') {
      decoder.Flush(&decoded);
      return Consume(decoded);
    }
    const std::string robot = (line[0] & 1) != 0 ? "B" : "A";
    const bool sent = (line[0] & 2) != 0;
    line.remove_prefix(1);
    auto message = usarsim::Decode(line);
    if (!message) {
      Check(!message.error().what.empty());
      return;
    }
    if (!sent && station::IsClientCommand(*message)) return;
    const Status st = decoder.Feed(robot, *message, &decoded);
    if (!st) {
      Check(!st.error().what.empty() && decoded.empty());
      return;
    }
    Consume(decoded);
  }

  void Finish() {
    std::vector<station::StreamInput> decoded;
    decoder.Flush(&decoded);
    Consume(decoded);
    for (auto& [name, tracks] : robots) {
      tracks->FinishTrack();
      (void)tracks->TrajectoryEntries();
      (void)tracks->stats();
    }
    graph.Snapshot()->ForEachNode([](const graph::Node& n) { Check(Finite(n.world_T_node)); });
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  Intake intake;
  while (!bytes.empty()) {
    const std::size_t end = std::min(bytes.find('\n'), bytes.size());
    intake.OnLine(bytes.substr(0, end));
    bytes.remove_prefix(std::min(end + 1, bytes.size()));
  }
  intake.Finish();
  return 0;
}

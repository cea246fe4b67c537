// A replay for the operator (issue 16): `manifold replay LOG --web PORT --speed X` plays a
// recorded session or a CARMEN log in the mission's page at X times the data's own time (the
// scans' stamps: a session log's sim time, a CARMEN log's clock). ReplayPacer waits until each
// scan is due; ReplayView publishes a view of the robots, the map (a live map kept from the
// graph, as in a mission), landmarks, components and closures every view_period_s. Both run on
// the replay's thread, between its SLAM steps.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "graph/graph.h"
#include "station/live_map.h"
#include "station/mission_clock.h"
#include "station/operator_view.h"
#include "station/robot_tracks.h"
#include "station/stream_decoder.h"
#include "station/view_builder.h"

namespace manifold::station {

struct PacerOptions {
  double speed = 1.0;       // data seconds per wall second; <= 0: no waiting at all
  double max_wait_s = 5.0;  // a longer gap in the data is not waited out: the pace restarts
};

// Holds each data time to wall time: the first one starts the clock; later ones are due at
// start + (t - t_first) / speed. Times that go back are due at once.
class ReplayPacer {
 public:
  ReplayPacer(PacerOptions options, MissionClock& clock) : options_(options), clock_(clock) {}
  // Sleeps (on the clock) until data time t_s is due.
  void WaitUntil(double t_s);

 private:
  PacerOptions options_;
  MissionClock& clock_;
  bool started_ = false;
  double wall0_s_ = 0.0, data0_s_ = 0.0;
};

class ReplayView {
 public:
  // `view` may be null (no page): then only the pacing is done, when speed > 0.
  ReplayView(OperatorView* view, std::string title, double speed,
             MissionClock& clock = SteadyMissionClock());

  using Robots = std::map<std::string, std::unique_ptr<RobotTracks>>;
  // After each input was processed: waits until it is due, publishes a view when one is due.
  // progress: the share of the log read (0..1).
  void OnInput(const StreamInput& input, double progress, const graph::Graph& graph,
               const Robots& robots);
  // The last view (ended), once the outputs are written.
  void Finish(const graph::Graph& graph, const Robots& robots);

 private:
  void Publish(const graph::Graph& graph, const Robots& robots, bool ended);
  // The robot's place in the views (first seen, first): trails stay with their robots.
  std::size_t IndexOf(const std::string& name);

  OperatorView* view_;
  std::string title_;
  double speed_;
  MissionClock& clock_;
  ReplayPacer pacer_;
  LiveMap map_;
  ViewBuilder builder_;
  std::vector<std::string> order_;             // robot names, in view order
  std::map<std::string, double> last_scan_s_;  // data time of each robot's latest scan
  double first_s_ = -1.0, now_s_ = -1.0;       // data times
  double progress_ = 0.0;
  double last_publish_s_ = -1e300;  // wall
};

}  // namespace manifold::station

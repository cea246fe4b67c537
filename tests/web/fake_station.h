// A fake station for the web server's tests and benchmark: a scripted mission in a walled room
// (robots driving circles, landmarks, frontiers, closures, components) as a sequence of Views,
// and an action sink that records what reaches it.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "web/server.h"
#include "web/view.h"

namespace manifold::web::testing {

// A width_m x height_m room (outer walls, one inner wall with a door), all known; the outside
// unknown. Origin (0, 0), 0.05 m cells, 1 m of unknown margin around the room.
std::shared_ptr<const MapImage> RoomMap(std::uint64_t revision, double width_m = 12.0,
                                        double height_m = 8.0);

struct ScriptOptions {
  int robots = 3;
  std::size_t trail_points = 200;  // poses of each robot's trail, 0.2 s apart
  double room_width_m = 12.0;
  double room_height_m = 8.0;
  int scan_beams = 181;
};

// Robot i (named "Robot<i+1>") drives a 1 m circle around its own centre in the room; step k is
// t = 0.5 k s. Robot states cycle through the RobotState values with i; landmarks, frontiers,
// closures and one component per robot pair are fixed.
View ScriptedView(int step, const ScriptOptions& options, std::shared_ptr<const MapImage> map);

// Where robot i is at step k (the pose ScriptedView puts in its RobotView).
geometry::SE2 ScriptedPose(int robot, int step, const ScriptOptions& options);

class RecordingSink {
 public:
  // The sink to give the server; it records every action it receives and answers `answer`.
  ActionSink sink();
  std::vector<Action> actions() const;
  void set_answer(Status answer);

 private:
  mutable std::mutex mu_;
  std::vector<Action> actions_;
  Status answer_ = OkStatus();
};

}  // namespace manifold::web::testing

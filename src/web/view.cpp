#include "web/view.h"

namespace manifold::web {

const char* ToString(RobotState state) {
  switch (state) {
    case RobotState::kStarting:
      return "starting";
    case RobotState::kExploring:
      return "exploring";
    case RobotState::kGoingToFrontier:
      return "going to frontier";
    case RobotState::kGoingToGoal:
      return "going to goal";
    case RobotState::kRecovering:
      return "recovering";
    case RobotState::kPaused:
      return "paused";
    case RobotState::kLost:
      return "lost";
    case RobotState::kDisconnected:
      return "disconnected";
    case RobotState::kDone:
      return "done";
  }
  return "unknown";
}

}  // namespace manifold::web

#include "common/ids.h"

namespace manifold {

std::string ToString(RobotId id) { return "r" + std::to_string(id.value); }

std::string ToString(NodeId id) { return ToString(id.robot) + "/" + std::to_string(id.index); }

std::string ToString(LandmarkType t) { return t == LandmarkType::kRfid ? "rfid" : "victim"; }

std::string ToString(LandmarkId id) { return ToString(id.type) + ":" + std::to_string(id.id); }

}  // namespace manifold

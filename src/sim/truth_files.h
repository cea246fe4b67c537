// The truth files of `manifold sim --truth-out DIR`: DIR/<robot>.tum (TUM trajectory, `t x y z
// qx qy qz qw`, world frame; Sturm et al., IROS 2012) for every robot seen, DIR/landmarks.csv
// (`type,id,x,y`, tags then victims) and DIR/victim_sensor/<robot>.tum (the true pose at every
// report of the robot's victim sensor, for robots whose sensor reported). Written atomically. A
// leaf module over sim and io, so that neither the simulator nor its server depends on file
// formats.
#pragma once

#include <string>

#include "common/result.h"
#include "sim/truth.h"

namespace manifold::sim {

// Writes every file it can. A robot whose name breaks the station's rules (io::ValidateRobotName:
// at most 64 bytes, no spaces; unique after io::SafeFileName: of 'a/b' and 'a_b', the second in
// name order) gets no files, and the result is then an Error naming each such robot and why;
// landmarks.csv and the other robots' files are written all the same.
Status WriteTruthFiles(const std::string& dir, const Truth& truth);

// landmarks.csv text: header `type,id,x,y`, tags then victims (4 decimals).
std::string TruthLandmarksCsv(const Truth& truth);

}  // namespace manifold::sim

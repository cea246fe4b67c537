// Landmark accuracy against the simulator's truth: the RMS error of the reported victims and
// RFID tags, the metric-quality measure of the 2006 RoboCup Rescue Virtual Robots competition
// (Balakirsky, Carpin, Kleiner, Lewis, Visser, Wang, Ziparo, "Towards heterogeneous robot teams
// for disaster mitigation: results and performance metrics from RoboCup Rescue", Journal of
// Field Robotics 24(11-12), 2007), with what was found, missed and falsely reported.
//
// Pairing, per kind (victims, tags):
// - by id (RFID tags always; victims when match_victims_by_id, as VictRFID reports the truth's
//   id): an estimate pairs with the true landmark of its id, however far; an id the truth lacks
//   is false;
// - by position (victims by default: VictSensor victims are numbered by the team, and a judge
//   does not know a team's numbers either): greedily the closest remaining (estimate, truth)
//   pair, while closer than match_radius_m (2 m, the rules' radius of one victim).
// found = pairs; missed = true landmarks without a pair; false = estimates without one. The RMS
// and the largest error are over the pairs (0 without pairs, where FormatLandmarkScore shows
// "-" and the demo's score.yaml null).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "common/ids.h"
#include "common/result.h"
#include "io/landmarks_csv.h"

namespace manifold::evaluation {

struct LandmarkScoreOptions {
  double match_radius_m = 2.0;
  bool match_victims_by_id = false;
};

struct LandmarkPair {
  LandmarkId estimate;
  LandmarkId truth;
  double error_m = 0.0;
};

struct KindScore {
  std::size_t truth = 0, estimates = 0, found = 0, missed = 0, false_reports = 0;
  double rms_m = 0.0, max_m = 0.0;
  std::vector<LandmarkPair> pairs;  // closest first (by position) or by truth id
  std::vector<LandmarkId> missed_ids, false_ids;
};

struct LandmarkScore {
  KindScore victims;
  KindScore tags;
};

LandmarkScore ScoreLandmarks(const std::vector<io::LandmarkRow>& estimates,
                             const std::vector<io::LandmarkRow>& truth,
                             const LandmarkScoreOptions& options = {});

// A station's reported landmarks: a landmarks.csv (io/landmarks_csv.h); a victims.txt or a
// tags.csv of the judges' report (victims or tags only); a report folder (its victims.txt and
// tags.csv); or an output folder (its report/ when there is one, else its landmarks.csv).
Result<std::vector<io::LandmarkRow>> ReadReportedLandmarks(const std::string& path);

// estimates: any of ReadReportedLandmarks' forms; truth: a landmarks.csv.
Result<LandmarkScore> ScoreLandmarkFiles(const std::string& estimates,
                                         const std::string& truth_csv,
                                         const LandmarkScoreOptions& options = {});

// A small table: per kind truth, estimates, found, missed, false, RMS and max error.
std::string FormatLandmarkScore(const LandmarkScore& score);

}  // namespace manifold::evaluation

// The text reports a RoboCup Rescue Virtual Robots team hands the judges after a run, from the
// plain values of mapping/report_input.h (victims already merged, mapping/victim_merge.h):
// - victims.txt, the league's victim report: one line `<id>, <x>, <y>, 0, <method>` per victim
//   (metres, 2 decimals, world frame; 0 is z), closed by a line `END`;
// - victims.csv: id, name, status, x, y, sightings, spread of the sightings (m), first seen
//   (simulation time, s), the robot that saw it first;
// - tags.csv: the RFID tags, found in the world or dropped (by whom, where, when);
// - report.yaml: explored and cleared area, victims found, distance per robot, mission time and
//   the files written.
// CSV fields holding a comma, a quote or a line break are quoted (RFC 4180).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "common/result.h"
#include "io/landmarks_csv.h"
#include "mapping/report_input.h"

namespace manifold::io {

std::string FormatVictimsTxt(const std::vector<mapping::VictimEstimate>& victims);
std::string FormatVictimsCsv(const std::vector<mapping::VictimEstimate>& victims);
std::string FormatTagsCsv(const std::vector<mapping::TagEstimate>& tags);

struct ReportSummary {
  mapping::MissionInfo info;
  double explored_m2 = 0.0;
  double cleared_m2 = 0.0;
  std::size_t victims_found = 0;
  std::size_t rfid_tags = 0;
  std::vector<std::pair<std::string, double>> distance_m;  // per robot, in path order
  std::vector<std::string> files;                          // written, relative to the bundle
};

std::string FormatReportYaml(const ReportSummary& summary);

// victims.txt read back as landmarks (type victim, its id and position): lines up to END, each
// `<id>, <x>, <y>, <z>, <method>`; blank lines skipped. A malformed line or no END is an error
// naming `where` and the line.
Result<std::vector<LandmarkRow>> ParseVictimsTxt(const std::string& text, const std::string& where);
// tags.csv read back as landmarks (type rfid, its id and position; the header checked).
Result<std::vector<LandmarkRow>> ParseTagsCsv(const std::string& text, const std::string& where);

}  // namespace manifold::io

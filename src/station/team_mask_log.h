// The teammate positions each live scan was masked with (team_mask.h), recorded in the session
// log so that its replay masks the same beams. Live, a robot's SLAM thread reads its teammates'
// latest estimates from the team board (team_board.h) when the scan arrives, and which of their
// reports have come in by then depends on thread timing; a replay, in the log's order, would see
// other ones, and a teammate near the robot would then be masked differently (a different map
// and trajectory). With the positions in the log, the replay is exact again.
//
// In the log (io/session_log.h): the metadata line "# team_masks recorded" says that every
// scan's mask is recorded; one comment per masked scan (none for a scan nothing was masked
// from), written by the robot's SLAM thread after the scan's own record:
//   # team <robot> <scan time_s> <n> <x1> <y1> ... <xn> <yn>
// numbers in the shortest form that reads back to the same double. Pure, but for Read.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/se2.h"

namespace manifold::station {

inline constexpr const char* kTeamMasksKey = "team_masks";  // metadata key; value "recorded"

struct TeamMaskRecord {
  std::string robot;
  double time_s = 0.0;  // the scan's own time stamp
  std::vector<geometry::Point2> others;
};

// The comment's text (without "# ").
std::string FormatTeamMask(std::string_view robot, double time_s,
                           const std::vector<geometry::Point2>& others);
// The record of a comment's text; nullopt when it is not a team mask comment or is corrupt.
std::optional<TeamMaskRecord> ParseTeamMask(std::string_view comment_text);

class RecordedTeamMasks {
 public:
  // The masks of a session log; none (recorded() false) for a log without "# team_masks
  // recorded" in its header (an older session log, a CARMEN log) or a path that is not a
  // readable session log (the scan source reports that). Reads the log once more, beside the
  // scan source: a scan's comment follows its record, by as long as the SLAM thread lagged.
  static RecordedTeamMasks Read(const std::string& path);
  void Add(TeamMaskRecord record);
  void set_recorded(bool recorded) { recorded_ = recorded; }

  // Whether the log recorded every scan's mask: then a scan without a record was masked from
  // nothing.
  bool recorded() const { return recorded_; }
  std::size_t size() const;
  // The positions robot's scan stamped time_s was masked with (consumed: a second scan with
  // the same stamp takes the next record); empty when none was recorded for it.
  std::vector<geometry::Point2> Take(const std::string& robot, double time_s);

 private:
  bool recorded_ = false;
  std::map<std::string, std::multimap<double, std::vector<geometry::Point2>>> by_robot_;
};

}  // namespace manifold::station

#include "io/mission_report.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "mapping/victim_merge.h"

namespace manifold::io {
namespace {

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string Fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// The first n comma-separated fields of a line, trimmed (later fields are left alone).
std::vector<std::string> LeadingFields(const std::string& line, std::size_t n) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (out.size() < n && start <= line.size()) {
    const std::size_t comma = std::min(line.find(',', start), line.size());
    std::string f = line.substr(start, comma - start);
    const auto b = f.find_first_not_of(" \t\r"), e = f.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? "" : f.substr(b, e - b + 1));
    start = comma + 1;
  }
  return out;
}

// id, x, y from the first three fields; false when they are not numbers.
bool ReadRow(const std::string& line, const std::string& type, LandmarkRow* row) {
  const std::vector<std::string> f = LeadingFields(line, 3);
  if (f.size() < 3) return false;
  char* end = nullptr;
  row->type = type;
  row->id = std::strtoll(f[0].c_str(), &end, 10);
  if (f[0].empty() || *end != '\0') return false;
  row->world_p.x = std::strtod(f[1].c_str(), &end);
  if (f[1].empty() || *end != '\0' || !std::isfinite(row->world_p.x)) return false;
  row->world_p.y = std::strtod(f[2].c_str(), &end);
  return !f[2].empty() && *end == '\0' && std::isfinite(row->world_p.y);
}

}  // namespace

Result<std::vector<LandmarkRow>> ParseVictimsTxt(const std::string& text,
                                                 const std::string& where) {
  std::istringstream in(text);
  std::string line;
  std::vector<LandmarkRow> rows;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (LeadingFields(line, 1)[0] == "END") return rows;
    LandmarkRow row;
    if (!ReadRow(line, "victim", &row) || LeadingFields(line, 5).size() < 5) {
      return Error{"not `<id>, <x>, <y>, <z>, <method>`: " + line, where + ":" + std::to_string(n)};
    }
    rows.push_back(row);
  }
  return Error{"no END line", where};
}

Result<std::vector<LandmarkRow>> ParseTagsCsv(const std::string& text, const std::string& where) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line.rfind("id,x,y", 0) != 0) {
    return Error{"no `id,x,y,...` header", where + ":1"};
  }
  std::vector<LandmarkRow> rows;
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    LandmarkRow row;
    if (!ReadRow(line, "rfid", &row)) {
      return Error{"not `<id>,<x>,<y>,...`: " + line, where + ":" + std::to_string(n)};
    }
    rows.push_back(row);
  }
  return rows;
}

std::string FormatVictimsTxt(const std::vector<mapping::VictimEstimate>& victims) {
  std::string out;
  for (const auto& v : victims) {
    out += std::to_string(v.id) + ", " + Fixed(v.world_p.x, 2) + ", " + Fixed(v.world_p.y, 2) +
           ", 0, " + (v.method.empty() ? std::string("unknown") : v.method) + "\n";
  }
  return out + "END\n";
}

std::string FormatVictimsCsv(const std::vector<mapping::VictimEstimate>& victims) {
  std::string out = "id,name,status,x,y,sightings,spread_m,first_seen_s,robot\n";
  for (const auto& v : victims) {
    const auto first = mapping::FirstSighting(v);
    out += std::to_string(v.id) + "," + CsvField(v.name) + "," +
           CsvField(v.status.empty() ? "unknown" : v.status) + "," + Fixed(v.world_p.x, 3) + "," +
           Fixed(v.world_p.y, 3) + "," + std::to_string(v.sightings.size()) + "," +
           Fixed(mapping::SightingSpread(v), 3) + "," + (first ? Fixed(first->time_s, 2) : "") +
           "," + (first ? CsvField(first->robot) : "") + "\n";
  }
  return out;
}

std::string FormatTagsCsv(const std::vector<mapping::TagEstimate>& tags) {
  std::string out = "id,x,y,sightings,source,dropped_by,drop_x,drop_y,drop_time_s\n";
  for (const auto& t : tags) {
    const bool dropped = !t.dropped_by.empty();
    out += std::to_string(t.id) + "," + Fixed(t.world_p.x, 3) + "," + Fixed(t.world_p.y, 3) + "," +
           std::to_string(t.sightings) + "," + (dropped ? "dropped" : "world") + "," +
           CsvField(t.dropped_by) + "," +
           (t.dropped_at_world
                ? Fixed(t.dropped_at_world->x, 3) + "," + Fixed(t.dropped_at_world->y, 3)
                : std::string(",")) +
           "," + (t.dropped_time_s ? Fixed(*t.dropped_time_s, 2) : "") + "\n";
  }
  return out;
}

std::string FormatReportYaml(const ReportSummary& s) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "team" << YAML::Value << s.info.team;
  e << YAML::Key << "mission" << YAML::Value << s.info.mission;
  e << YAML::Key << "date_time" << YAML::Value << s.info.date_time;
  e << YAML::Key << "mission_time_s" << YAML::Value << Fixed(s.info.mission_time_s, 1);
  e << YAML::Key << "explored_m2" << YAML::Value << Fixed(s.explored_m2, 2);
  e << YAML::Key << "cleared_m2" << YAML::Value << Fixed(s.cleared_m2, 2);
  e << YAML::Key << "victims_found" << YAML::Value << s.victims_found;
  e << YAML::Key << "rfid_tags" << YAML::Value << s.rfid_tags;
  e << YAML::Key << "robots" << YAML::Value << YAML::BeginSeq;
  for (const auto& [name, d] : s.distance_m) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << name << YAML::Key
      << "distance_m" << YAML::Value << Fixed(d, 2) << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "files" << YAML::Value << YAML::BeginSeq;
  for (const auto& f : s.files) e << f;
  e << YAML::EndSeq << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace manifold::io

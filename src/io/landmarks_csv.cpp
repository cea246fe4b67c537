#include "io/landmarks_csv.h"

#include <charconv>
#include <cstdio>
#include <sstream>

#include "io/atomic_file.h"

namespace manifold::io {
namespace {

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) out.push_back(field);
  return out;
}

template <typename T>
bool Parse(const std::string& s, T* v) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), *v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// One data line into `row`; an error message, or "" when it is fine.
std::string ParseRow(const std::vector<std::string>& f, LandmarkRow* row) {
  if (f.size() < 4) return "expected type,id,x,y";
  if (f[0] != "rfid" && f[0] != "victim") {
    return "unknown landmark type '" + f[0] + "' (rfid or victim)";
  }
  row->type = f[0];
  if (!Parse(f[1], &row->id) || !Parse(f[2], &row->world_p.x) || !Parse(f[3], &row->world_p.y)) {
    return "malformed id or coordinate";
  }
  return "";
}

}  // namespace

std::string FormatLandmarksCsv(const std::vector<LandmarkRow>& rows, int decimals,
                               bool with_sightings) {
  std::string out = with_sightings ? "type,id,x,y,sightings,spread_m\n" : "type,id,x,y\n";
  char buf[192];
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof buf, "%s,%lld,%.*f,%.*f", r.type.c_str(),
                  static_cast<long long>(r.id), decimals, r.world_p.x, decimals, r.world_p.y);
    out += buf;
    if (with_sightings) {
      std::snprintf(buf, sizeof buf, ",%zu,%.*f", r.sightings, decimals, r.spread_m);
      out += buf;
    }
    out += "\n";
  }
  return out;
}

Result<std::vector<LandmarkRow>> ParseLandmarksCsv(const std::string& text,
                                                   const std::string& where) {
  std::vector<LandmarkRow> out;
  std::stringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const auto f = Split(line);
    const std::string at = where + ":" + std::to_string(line_no);
    if (line_no == 1) {
      if (f.size() < 4 || f[0] != "type" || f[1] != "id" || f[2] != "x" || f[3] != "y") {
        return Error{"expected the header type,id,x,y", at};
      }
      continue;
    }
    LandmarkRow row;
    if (const std::string e = ParseRow(f, &row); !e.empty()) return Error{e, at};
    out.push_back(row);
  }
  if (line_no == 0) return Error{"empty file (expected the header type,id,x,y)", where};
  return out;
}

Result<std::vector<LandmarkRow>> ReadLandmarksCsv(const std::string& path) {
  auto text = ReadFile(path);
  if (!text) return text.error();
  return ParseLandmarksCsv(*text, path);
}

}  // namespace manifold::io

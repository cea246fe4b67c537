#include "station/team_mask_log.h"

#include <charconv>

#include "io/session_log.h"

namespace manifold::station {

namespace {

constexpr std::string_view kPrefix = "team ";

void Append(std::string& out, double v) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof(buffer), v).ptr;
  out.push_back(' ');
  out.append(buffer, end);
}

// The next space-separated word of `text` from `at`, advancing it; "" at the end.
std::string_view Word(std::string_view text, std::size_t& at) {
  while (at < text.size() && text[at] == ' ') ++at;
  const std::size_t begin = at;
  while (at < text.size() && text[at] != ' ') ++at;
  return text.substr(begin, at - begin);
}

template <typename T>
bool Number(std::string_view word, T& v) {
  if (word.empty()) return false;
  const auto r = std::from_chars(word.data(), word.data() + word.size(), v);
  return r.ec == std::errc() && r.ptr == word.data() + word.size();
}

}  // namespace

std::string FormatTeamMask(std::string_view robot, double time_s,
                           const std::vector<geometry::Point2>& others) {
  std::string out(kPrefix);
  out.append(robot);
  Append(out, time_s);
  out += ' ' + std::to_string(others.size());
  for (const auto& p : others) {
    Append(out, p.x);
    Append(out, p.y);
  }
  return out;
}

std::optional<TeamMaskRecord> ParseTeamMask(std::string_view text) {
  if (text.substr(0, kPrefix.size()) != kPrefix) return std::nullopt;
  std::size_t at = kPrefix.size();
  TeamMaskRecord r;
  r.robot = std::string(Word(text, at));
  std::size_t n = 0;
  if (r.robot.empty() || !Number(Word(text, at), r.time_s) || !Number(Word(text, at), n)) {
    return std::nullopt;
  }
  for (std::size_t i = 0; i < n; ++i) {
    geometry::Point2 p;
    if (!Number(Word(text, at), p.x) || !Number(Word(text, at), p.y)) return std::nullopt;
    r.others.push_back(p);
  }
  if (!Word(text, at).empty()) return std::nullopt;
  return r;
}

RecordedTeamMasks RecordedTeamMasks::Read(const std::string& path) {
  RecordedTeamMasks out;
  auto reader = io::SessionLogReader::Open(path);
  if (!reader) return out;  // not a session log: the scan source says what it is
  for (const auto& [key, value] : reader->metadata()) {
    if (key == kTeamMasksKey && value == "recorded") out.recorded_ = true;
  }
  if (!out.recorded_) return out;
  // A read error part way ends the masks where it ends the replay's records (the scan source
  // reports it).
  reader->ForEachComment([&](std::string_view text) {
    if (auto r = ParseTeamMask(text)) out.Add(std::move(*r));
  });
  return out;
}

void RecordedTeamMasks::Add(TeamMaskRecord record) {
  by_robot_[record.robot].emplace(record.time_s, std::move(record.others));
}

std::size_t RecordedTeamMasks::size() const {
  std::size_t n = 0;
  for (const auto& [robot, masks] : by_robot_) n += masks.size();
  return n;
}

std::vector<geometry::Point2> RecordedTeamMasks::Take(const std::string& robot, double time_s) {
  const auto r = by_robot_.find(robot);
  if (r == by_robot_.end()) return {};
  const auto it = r->second.find(time_s);
  if (it == r->second.end()) return {};
  std::vector<geometry::Point2> out = std::move(it->second);
  r->second.erase(it);
  return out;
}

}  // namespace manifold::station

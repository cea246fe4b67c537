#include "io/g2o.h"

#include <array>
#include <charconv>
#include <cmath>

#include "io/atomic_file.h"

namespace manifold::io {
namespace {

// Splits a line on blanks.
std::vector<std::string_view> Tokens(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t k = 0;
  while (k < line.size()) {
    while (k < line.size() && (line[k] == ' ' || line[k] == '\t' || line[k] == '\r')) ++k;
    const std::size_t start = k;
    while (k < line.size() && line[k] != ' ' && line[k] != '\t' && line[k] != '\r') ++k;
    if (k > start) out.push_back(line.substr(start, k - start));
  }
  return out;
}

template <typename T>
bool ParseNumber(std::string_view s, T* value) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), *value);
  if (ec != std::errc() || end != s.data() + s.size()) return false;
  if constexpr (std::is_floating_point_v<T>) return std::isfinite(*value);
  return true;
}

// Parses tokens[1..] as `ids` integers followed by `reals` doubles; nullopt names the problem.
std::optional<std::string> ParseFields(const std::vector<std::string_view>& tokens, std::size_t ids,
                                       std::size_t reals, std::int64_t* id_out, double* real_out) {
  if (tokens.size() != 1 + ids + reals) {
    return std::string(tokens[0]) + " needs " + std::to_string(ids + reals) + " fields, found " +
           std::to_string(tokens.size() - 1);
  }
  for (std::size_t k = 0; k < ids; ++k) {
    if (!ParseNumber(tokens[1 + k], &id_out[k])) {
      return "bad id '" + std::string(tokens[1 + k]) + "'";
    }
  }
  for (std::size_t k = 0; k < reals; ++k) {
    if (!ParseNumber(tokens[1 + ids + k], &real_out[k])) {
      return "bad number '" + std::string(tokens[1 + ids + k]) + "'";
    }
  }
  return std::nullopt;
}

std::optional<std::string> ParseLine(const std::vector<std::string_view>& tokens,
                                     graph::PoseGraph* g) {
  std::int64_t ids[2];
  double v[9];
  if (tokens[0] == "VERTEX_SE2") {
    if (auto bad = ParseFields(tokens, 1, 3, ids, v)) return bad;
    g->vertices.push_back({ids[0], geometry::SE2(v[0], v[1], v[2])});
  } else if (tokens[0] == "EDGE_SE2") {
    if (auto bad = ParseFields(tokens, 2, 9, ids, v)) return bad;
    Eigen::Matrix3d info;
    info << v[3], v[4], v[5], v[4], v[6], v[7], v[5], v[7], v[8];
    g->edges.push_back({ids[0], ids[1], geometry::SE2(v[0], v[1], v[2]), info});
  } else if (tokens[0] != "FIX") {
    return "unknown tag '" + std::string(tokens[0]) + "'";
  }
  return std::nullopt;
}

void Append(std::string* out, double value) {
  std::array<char, 32> buf;
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), value);
  out->push_back(' ');
  out->append(buf.data(), end);
}

}  // namespace

Result<graph::PoseGraph> ParseG2o(std::string_view text, const std::string& source) {
  graph::PoseGraph g;
  std::size_t line_number = 0;
  while (!text.empty()) {
    ++line_number;
    const std::size_t eol = text.find('\n');
    const std::string_view line = text.substr(0, eol);
    text = eol == std::string_view::npos ? std::string_view() : text.substr(eol + 1);
    const auto tokens = Tokens(line);
    if (tokens.empty() || tokens[0][0] == '#') continue;
    if (auto bad = ParseLine(tokens, &g)) {
      return Error{*bad, source + ":" + std::to_string(line_number)};
    }
  }
  if (auto ends = graph::ResolveEdges(g); !ends.ok()) return ends.error().In(source);
  return g;
}

Result<graph::PoseGraph> ReadG2o(const std::string& path) {
  auto text = ReadFile(path);
  if (!text.ok()) return text.error();
  return ParseG2o(*text, path);
}

std::string FormatG2o(const graph::PoseGraph& g) {
  std::string out;
  out.reserve(48 * g.vertices.size() + 160 * g.edges.size());
  for (const auto& v : g.vertices) {
    out += "VERTEX_SE2 " + std::to_string(v.id);
    for (double x : {v.pose.x(), v.pose.y(), v.pose.theta()}) Append(&out, x);
    out += '\n';
  }
  for (const auto& e : g.edges) {
    out += "EDGE_SE2 " + std::to_string(e.from) + ' ' + std::to_string(e.to);
    for (double x : {e.delta.x(), e.delta.y(), e.delta.theta()}) Append(&out, x);
    const Eigen::Matrix3d& I = e.information;
    for (double x : {I(0, 0), I(0, 1), I(0, 2), I(1, 1), I(1, 2), I(2, 2)}) Append(&out, x);
    out += '\n';
  }
  return out;
}

Status WriteG2o(const std::string& path, const graph::PoseGraph& g) {
  return WriteFileAtomically(path, FormatG2o(g));
}

Result<G2oExport> FormatGraphG2o(const graph::GraphData& data) {
  auto converted = graph::ToPoseGraph(data);
  if (!converted.ok()) return converted.error();
  return G2oExport{FormatG2o(converted->graph), std::move(converted->node_ids)};
}

Status WriteGraphG2o(const std::string& path, const graph::GraphData& data) {
  auto exported = FormatGraphG2o(data);
  if (!exported.ok()) return exported.error().In(path);
  return WriteFileAtomically(path, exported->text);
}

}  // namespace manifold::io

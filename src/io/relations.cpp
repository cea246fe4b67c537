#include "io/relations.h"

#include "io/line_reader.h"

namespace manifold::io {

Result<std::vector<Relation>> ReadRelations(const std::string& path) {
  auto lines = LineReader::Open(path);
  if (!lines.ok()) return lines.error();
  std::vector<Relation> out;
  while (const auto line = lines->Next()) {
    const auto f = SplitFields(*line);
    if (f.empty() || f[0].front() == '#') continue;
    const std::string where = path + ":" + std::to_string(lines->line_no());
    if (f.size() != 8) {
      return Error{
          "expected 8 fields 't1 t2 x y z roll pitch yaw', found " + std::to_string(f.size()),
          where};
    }
    double v[8];
    for (int i = 0; i < 8; ++i) {
      const auto d = ParseDouble(f[i]);
      if (!d) return Error{"field " + std::to_string(i + 1) + " is not a number", where};
      v[i] = *d;
    }
    out.push_back({v[0], v[1], geometry::SE2(v[2], v[3], v[7])});
  }
  if (lines->error()) return lines->error().value();
  return out;
}

}  // namespace manifold::io

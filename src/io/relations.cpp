#include "io/relations.h"

#include "io/line_reader.h"

namespace manifold::io {

Result<std::vector<Relation>> ReadRelations(const std::string& path) {
  std::vector<Relation> out;
  const Status s = ReadNumberRows(path, 8, "t1 t2 x y z roll pitch yaw",
                                  [&](std::span<const double> v, const std::string&) {
                                    out.push_back({v[0], v[1], geometry::SE2(v[2], v[3], v[7])});
                                    return OkStatus();
                                  });
  if (!s) return s.error();
  return out;
}

}  // namespace manifold::io

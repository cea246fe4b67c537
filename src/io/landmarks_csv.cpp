#include "io/landmarks_csv.h"

#include <cstdio>

namespace manifold::io {

std::string FormatLandmarksCsv(const std::vector<LandmarkRow>& rows, int decimals) {
  std::string out = "type,id,x,y\n";
  char buf[160];
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof buf, "%s,%lld,%.*f,%.*f\n", r.type.c_str(),
                  static_cast<long long>(r.id), decimals, r.world_p.x, decimals, r.world_p.y);
    out += buf;
  }
  return out;
}

}  // namespace manifold::io

// What the fuzz targets' own checks share: an abort the fuzzer reports as a crash, and a pose
// with every coordinate finite. Fuzz-build only (tests/fuzz).
#pragma once

#include <cmath>
#include <cstdlib>

#include "geometry/se2.h"

namespace manifold::fuzz {

// A broken promise of the code under test: abort, so libFuzzer keeps the input.
inline void Check(bool ok) {
  if (!ok) std::abort();
}

inline bool Finite(const geometry::SE2& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.theta());
}

}  // namespace manifold::fuzz

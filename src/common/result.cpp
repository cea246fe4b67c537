#include "common/result.h"

namespace manifold {

std::string Error::Message() const { return where.empty() ? what : where + ": " + what; }

Error Error::In(const std::string& outer) const {
  return Error{what, where.empty() ? outer : outer + ": " + where};
}

}  // namespace manifold

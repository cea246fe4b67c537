#include "io/flat_yaml.h"

namespace manifold::io {

std::string FormatFlatYaml(const YamlFields& fields, int indent) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  std::string out;
  for (const auto& [k, v] : fields) out += pad + k + (v.empty() ? ":" : ": " + v) + "\n";
  return out;
}

}  // namespace manifold::io

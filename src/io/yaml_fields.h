// Table-driven reading of YAML option sections, shared by every config loader in io/
// (STYLE.md practice 2): each field names its key, where its value goes and the range it may
// take; an unknown key, a wrong type or an out-of-range value is an error naming the key.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "common/result.h"

#include <yaml-cpp/yaml.h>

namespace manifold::io {

struct Field {
  const char* key;
  std::variant<double*, bool*, int*, std::int64_t*, std::string*> target;
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;                 // lo itself is out of range
  std::vector<std::string> choices = {};  // for strings: the allowed values (empty = any)
};

// Parses a YAML file: "cannot open file" or "YAML syntax error: ..." naming the path.
Result<YAML::Node> LoadYamlFile(const std::string& path);

// Reads one scalar into f.target; `where` names it in errors ("file.yaml: slam.matcher.x").
Status ReadField(const Field& f, const YAML::Node& node, const std::string& where);

// A mapping whose keys are fields or nested sections (read by their own callback).
struct Section {
  std::vector<Field> fields;
  std::vector<std::pair<const char*, Section>> children;
};
// Reads `node` (a mapping) against the section; absent keys keep their values.
Status ReadSection(const YAML::Node& node, const std::string& where, const Section& section);

}  // namespace manifold::io

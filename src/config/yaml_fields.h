// Table-driven reading and writing of YAML options, shared by every config loader (STYLE.md
// practice 2): each field names its key, where its value goes and the range it may take; an
// unknown key, a wrong type or an out-of-range value is an error naming the file and the key
// ("config/slam.yaml: slam.matcher.max_iterations"). The same table writes the values back
// (WriteSection), so every configuration round-trips and a shipped file can be compared with
// the built-in defaults field by field.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "common/result.h"

namespace YAML {
class Node;
}

namespace manifold::config {

struct Field {
  const char* key;
  std::variant<double*, bool*, int*, std::int64_t*, std::string*> target;
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;                   // lo itself is out of range
  std::vector<std::string> choices = {};  // for strings: the allowed values (empty = any)
};

// A mapping whose keys are fields or nested sections. Keys in `read_by_caller` are skipped by
// ReadSection (the caller reads them, e.g. a list of robots) and not written by WriteSection.
struct NamedSection;
struct Section {
  std::vector<Field> fields;
  // Not std::pair<const char*, Section>: pair's constructors ask whether Section is default
  // constructible while it is still incomplete, which clang with libstdc++ 12 refuses.
  std::vector<NamedSection> children;
  std::vector<std::string> read_by_caller = {};
};
struct NamedSection {
  const char* key;
  Section section;
};

// Parses a YAML file of at most io::kMaxYamlFileBytes: "cannot open file", "is a directory",
// "larger than ..." or "YAML syntax error: ..." naming the path.
Result<YAML::Node> LoadYamlFile(const std::string& path);

// Scalars of one type; `where` names the key in errors.
Result<double> ReadYamlDouble(const YAML::Node& node, const std::string& where);
Result<std::int64_t> ReadYamlInt(const YAML::Node& node, const std::string& where);
Result<bool> ReadYamlBool(const YAML::Node& node, const std::string& where);
Result<std::string> ReadYamlString(const YAML::Node& node, const std::string& where);

// Reads one scalar into f.target (range and choices checked).
Status ReadField(const Field& f, const YAML::Node& node, const std::string& where);

// Reads `node` (a mapping) against the section; absent keys keep their values. `where` is the
// file (and key path) for errors: "file.yaml" at the top, then "file.yaml: a.b".
Status ReadSection(const YAML::Node& node, const std::string& where, const Section& section);

// The section's current values as block YAML, keys in table order, doubles in their shortest
// form that reads back to the same value.
std::string WriteSection(const Section& section);

}  // namespace manifold::config

// A flat YAML document (summary.yaml, score.yaml): `key: value` lines in the given order, each
// value already formatted (numbers with their decimals, strings quoted by the caller).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace manifold::io {

using YamlFields = std::vector<std::pair<std::string, std::string>>;

// One `key: value` line per field, indented by `indent` spaces (a nested mapping's entries);
// an empty value gives `key:` (the head of a nested mapping).
std::string FormatFlatYaml(const YamlFields& fields, int indent = 0);

}  // namespace manifold::io

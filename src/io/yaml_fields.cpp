#include "io/yaml_fields.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <sstream>

#include "io/sim_config.h"

namespace manifold::io {

namespace {

std::string RangeText(const Field& f) {
  std::ostringstream s;
  s << (f.lo_open ? "(" : "[") << f.lo << ", " << f.hi << "]";
  return s.str();
}

Status ReadString(const Field& f, const YAML::Node& node, const std::string& where) {
  auto v = ReadYamlString(node, where);
  if (!v) return v.error();
  if (!f.choices.empty()) {
    bool found = false;
    std::string all;
    for (const auto& c : f.choices) {
      found = found || c == *v;
      all += (all.empty() ? "" : ", ") + c;
    }
    if (!found) return Error{"value '" + *v + "' is not one of: " + all, where};
  }
  *std::get<std::string*>(f.target) = *v;
  return OkStatus();
}

}  // namespace

Result<YAML::Node> LoadYamlFile(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    return Error{"cannot open file", path};
  } catch (const YAML::Exception& e) {
    return Error{std::string("YAML syntax error: ") + e.what(), path};
  }
}

Status ReadField(const Field& f, const YAML::Node& node, const std::string& where) {
  if (std::holds_alternative<std::string*>(f.target)) return ReadString(f, node, where);
  if (std::holds_alternative<bool*>(f.target)) {
    auto b = ReadYamlBool(node, where);
    if (!b) return b.error();
    *std::get<bool*>(f.target) = *b;
    return OkStatus();
  }
  double v = 0.0;
  if (std::holds_alternative<double*>(f.target)) {
    auto d = ReadYamlDouble(node, where);
    if (!d) return d.error();
    v = *d;
  } else {
    auto i = ReadYamlInt(node, where);
    if (!i) return i.error();
    v = static_cast<double>(*i);
  }
  if (v < f.lo || v > f.hi || (f.lo_open && v <= f.lo)) {
    return Error{"value " + node.Scalar() + " is out of range " + RangeText(f), where};
  }
  if (auto* d = std::get_if<double*>(&f.target)) **d = v;
  if (auto* i = std::get_if<int*>(&f.target)) **i = static_cast<int>(v);
  if (auto* i = std::get_if<std::int64_t*>(&f.target)) **i = static_cast<std::int64_t>(v);
  return OkStatus();
}

Status ReadSection(const YAML::Node& node, const std::string& where, const Section& section) {
  if (!node.IsMap()) return Error{"expected a mapping", where};
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    const std::string at = where + "." + key;
    const Field* field = nullptr;
    for (const Field& f : section.fields) {
      if (key == f.key) field = &f;
    }
    if (field != nullptr) {
      if (Status s = ReadField(*field, kv.second, at); !s) return s;
      continue;
    }
    const Section* child = nullptr;
    for (const auto& [name, c] : section.children) {
      if (key == name) child = &c;
    }
    if (child == nullptr) return Error{"unknown key '" + key + "'", at};
    if (Status s = ReadSection(kv.second, at, *child); !s) return s;
  }
  return OkStatus();
}

}  // namespace manifold::io

#include "config/yaml_fields.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "io/atomic_file.h"

namespace manifold::config {

namespace {

std::string RangeText(const Field& f) {
  std::ostringstream s;
  s << (f.lo_open ? "(" : "[") << f.lo << ", " << f.hi << "]";
  return s.str();
}

Status ReadString(const Field& f, const YAML::Node& node, const std::string& where) {
  auto v = ReadYamlString(node, where);
  if (!v) return v.error();
  if (!f.choices.empty() && std::find(f.choices.begin(), f.choices.end(), *v) == f.choices.end()) {
    std::string all;
    for (const auto& c : f.choices) all += (all.empty() ? "" : ", ") + c;
    return Error{"value '" + *v + "' is not one of: " + all, where};
  }
  *std::get<std::string*>(f.target) = *v;
  return OkStatus();
}

// "file.yaml" + "key" -> "file.yaml: key"; "file.yaml: a" + "key" -> "file.yaml: a.key".
std::string Child(const std::string& where, const std::string& key) {
  return where + (where.find(": ") == std::string::npos ? ": " : ".") + key;
}

std::string ShortestDouble(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, r.ptr);
  // A whole number keeps a decimal point, so that it reads back as the double it is.
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

YAML::Node SectionNode(const Section& section) {
  YAML::Node node(YAML::NodeType::Map);
  for (const Field& f : section.fields) {
    std::visit(
        [&](auto* p) {
          using T = std::remove_pointer_t<decltype(p)>;
          if constexpr (std::is_same_v<T, double>) {
            node[f.key] = ShortestDouble(*p);
          } else {
            node[f.key] = *p;
          }
        },
        f.target);
  }
  for (const auto& [name, child] : section.children) node[name] = SectionNode(child);
  return node;
}

}  // namespace

Result<YAML::Node> LoadYamlFile(const std::string& path) {
  // Through io::ReadFile: a directory, /dev/zero or a huge file is a clear error (issue 13).
  Result<std::string> text = io::ReadFile(path, io::kMaxYamlFileBytes);
  if (!text.ok()) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return Error{"cannot open file", path};
    return text.error();
  }
  try {
    return YAML::Load(*text);
  } catch (const YAML::Exception& e) {
    return Error{std::string("YAML syntax error: ") + e.what(), path};
  }
}

Result<double> ReadYamlDouble(const YAML::Node& node, const std::string& where) {
  try {
    if (!node.IsScalar()) return Error{"expected a number", where};
    const double v = node.as<double>();
    if (!std::isfinite(v)) return Error{"expected a finite number", where};
    return v;
  } catch (const YAML::Exception&) {
    return Error{"expected a number, got '" + node.Scalar() + "'", where};
  }
}

Result<std::int64_t> ReadYamlInt(const YAML::Node& node, const std::string& where) {
  try {
    if (!node.IsScalar()) return Error{"expected an integer", where};
    return node.as<std::int64_t>();
  } catch (const YAML::Exception&) {
    return Error{"expected an integer, got '" + node.Scalar() + "'", where};
  }
}

Result<bool> ReadYamlBool(const YAML::Node& node, const std::string& where) {
  try {
    if (!node.IsScalar()) return Error{"expected true or false", where};
    return node.as<bool>();
  } catch (const YAML::Exception&) {
    return Error{"expected true or false, got '" + node.Scalar() + "'", where};
  }
}

Result<std::string> ReadYamlString(const YAML::Node& node, const std::string& where) {
  if (!node.IsScalar()) return Error{"expected a string", where};
  return node.Scalar();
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
    const std::string at = Child(where, key);
    const auto& caller = section.read_by_caller;
    if (std::find(caller.begin(), caller.end(), key) != caller.end()) continue;
    const auto field = std::find_if(section.fields.begin(), section.fields.end(),
                                    [&](const Field& f) { return key == f.key; });
    if (field != section.fields.end()) {
      if (Status s = ReadField(*field, kv.second, at); !s) return s;
      continue;
    }
    const auto child = std::find_if(section.children.begin(), section.children.end(),
                                    [&](const auto& c) { return key == c.key; });
    if (child == section.children.end()) return Error{"unknown key '" + key + "'", at};
    if (Status s = ReadSection(kv.second, at, child->section); !s) return s;
  }
  return OkStatus();
}

std::string WriteSection(const Section& section) {
  YAML::Emitter out;
  out << SectionNode(section);
  return std::string(out.c_str()) + "\n";
}

}  // namespace manifold::config

#include "engine/model/yaml_reader.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "engine/core/registry.h"

namespace fclass {

namespace {

/// At most 40 bytes of `s`, cut at a character boundary ("..." when shortened).
std::string shortened(const std::string& s) {
  if (s.size() <= 40) return s;
  size_t k = 40;
  while (k > 0 && (static_cast<unsigned char>(s[k]) & 0xC0) == 0x80) --k;
  return s.substr(0, k) + "...";
}

std::string nodeTypeName(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Scalar:
      if (n.Tag() == "!") return "the quoted text '" + shortened(n.Scalar()) + "'";
      return "'" + shortened(n.Scalar()) + "'";
    default:
      return "an undefined value";
  }
}

/// A scalar written without quotes: only such a scalar can be a number or a boolean
/// ('0.5' in quotes is text, as in JSON and the JSON Schemas).
bool isPlainScalar(const YAML::Node& n) { return n.IsScalar() && n.Tag() != "!"; }

bool isIdentifier(const std::string& s) {
  if (s.empty() || !(s[0] >= 'a' && s[0] <= 'z')) return false;
  for (char c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return true;
}
}  // namespace

const YamlField* YamlFields::get(const std::string& name) const {
  for (const YamlField& f : items)
    if (f.name == name) return &f;
  return nullptr;
}

std::string joinPath(const std::string& a, const std::string& b) {
  return a.empty() ? b : a + "." + b;
}

std::string indexPath(const std::string& a, size_t i) { return a + "[" + std::to_string(i) + "]"; }

std::string quoteNode(const YAML::Node& node) { return nodeTypeName(node); }

std::string oneLine(const std::string& s) {
  std::string out;
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out += buf;
    } else {
      out += c;
    }
  }
  return out;
}

SourceLocation YamlReader::at(const YAML::Node& node) const {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return {file_, 0, 0};
  return {file_, m.line + 1, m.column + 1};
}

void YamlReader::error(const YAML::Node& node, const std::string& key_path,
                       const std::string& message) {
  error(at(node), key_path, message);
}

void YamlReader::error(SourceLocation where, const std::string& key_path,
                       const std::string& message) {
  diagnostics_.push_back({std::move(where), oneLine(key_path), oneLine(message)});
}

std::optional<YamlFields> YamlReader::mapping(const YAML::Node& node, const std::string& path,
                                              const std::vector<std::string>& allowed,
                                              const std::vector<std::string>& required) {
  if (!node.IsMap()) {
    error(node, path, "expected a mapping, got " + nodeTypeName(node));
    return std::nullopt;
  }
  YamlFields out;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar()) {
      error(key, path, "keys must be plain names, got " + nodeTypeName(key));
      continue;
    }
    const std::string name = key.Scalar();
    if (const YamlField* first = out.get(name)) {
      const SourceLocation f = at(first->key);
      error(key, joinPath(path, name),
            "duplicate key '" + name + "' (first at line " + std::to_string(f.line) + ")");
      continue;
    }
    bool known = allowed.empty();
    for (const std::string& a : allowed) known = known || a == name;
    if (!known) {
      error(key, joinPath(path, name),
            "unknown key '" + name + "'; expected one of: " + joinIds(allowed));
      continue;
    }
    out.items.push_back({name, key, it->second});
  }
  for (const std::string& r : required)
    if (!out.get(r)) error(node, path, "missing required key '" + r + "'");
  return out;
}

std::optional<double> YamlReader::number(const YAML::Node& node, const std::string& path) {
  if (isPlainScalar(node)) {
    const std::string& s = node.Scalar();
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s.c_str(), &end);
    if (!s.empty() && end && *end == '\0') {
      if (std::isfinite(v) && errno != ERANGE) return v;
      if (!std::isnan(v)) {
        error(node, path, "number out of range: " + nodeTypeName(node));
        return std::nullopt;
      }
    }
  }
  error(node, path, "expected a number, got " + nodeTypeName(node));
  return std::nullopt;
}

std::optional<double> YamlReader::numberIn(const YAML::Node& node, const std::string& path,
                                           double lo, double hi) {
  std::optional<double> v = number(node, path);
  if (!v) return std::nullopt;
  if (*v < lo || *v > hi) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "must be within [%g, %g], got %g", lo, hi, *v);
    error(node, path, buf);
    return std::nullopt;
  }
  return v;
}

std::optional<long long> YamlReader::integer(const YAML::Node& node, const std::string& path) {
  if (isPlainScalar(node)) {
    const std::string& s = node.Scalar();
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (!s.empty() && end && *end == '\0') {
      if (errno != ERANGE) return v;
      error(node, path, "whole number out of range: " + nodeTypeName(node));
      return std::nullopt;
    }
  }
  error(node, path, "expected a whole number, got " + nodeTypeName(node));
  return std::nullopt;
}

std::optional<bool> YamlReader::boolean(const YAML::Node& node, const std::string& path) {
  if (isPlainScalar(node)) {
    const std::string& s = node.Scalar();
    if (s == "true") return true;
    if (s == "false") return false;
  }
  error(node, path, "expected true or false, got " + nodeTypeName(node));
  return std::nullopt;
}

std::optional<std::string> YamlReader::text(const YAML::Node& node, const std::string& path) {
  if (node.IsScalar()) return node.Scalar();
  error(node, path, "expected text, got " + nodeTypeName(node));
  return std::nullopt;
}

std::optional<std::string> YamlReader::identifier(const YAML::Node& node, const std::string& path) {
  if (node.IsScalar() && isIdentifier(node.Scalar())) return node.Scalar();
  error(node, path,
        "expected a name of lower-case letters, digits and '_' (starting with a letter), got " +
            nodeTypeName(node));
  return std::nullopt;
}

std::optional<std::vector<std::string>> YamlReader::identifierList(const YAML::Node& node,
                                                                   const std::string& path) {
  if (!node.IsSequence()) {
    error(node, path, "expected a list of names, got " + nodeTypeName(node));
    return std::nullopt;
  }
  std::vector<std::string> out;
  bool ok = true;
  for (size_t i = 0; i < node.size(); ++i) {
    std::optional<std::string> id = identifier(node[i], indexPath(path, i));
    if (id)
      out.push_back(*id);
    else
      ok = false;
  }
  if (!ok) return std::nullopt;
  return out;
}

}  // namespace fclass

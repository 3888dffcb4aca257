// Reading YAML nodes with their source locations, collecting Diagnostics instead of
// throwing, so that every problem of a file is reported at once.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/error.h"

namespace fclass {

/// A key of a YAML mapping with its value, both with their marks.
struct YamlField {
  std::string name;
  YAML::Node key;
  YAML::Node value;
};

/// The fields of one mapping in file order.
struct YamlFields {
  std::vector<YamlField> items;
  const YamlField* get(const std::string& name) const;
  bool has(const std::string& name) const { return get(name) != nullptr; }
};

class YamlReader {
 public:
  YamlReader(std::string file, std::vector<Diagnostic>& diagnostics)
      : file_(std::move(file)), diagnostics_(diagnostics) {}

  const std::string& file() const { return file_; }
  /// 1-based location of a node's first character.
  SourceLocation at(const YAML::Node& node) const;
  void error(const YAML::Node& node, const std::string& key_path, const std::string& message);
  void error(SourceLocation where, const std::string& key_path, const std::string& message);
  size_t errorCount() const { return diagnostics_.size(); }

  /// The fields of a mapping. Reports a node that is not a mapping, keys outside
  /// `allowed` (at the key), duplicate keys and missing `required` keys (at the mapping).
  std::optional<YamlFields> mapping(const YAML::Node& node, const std::string& path,
                                    const std::vector<std::string>& allowed,
                                    const std::vector<std::string>& required);
  std::optional<double> number(const YAML::Node& node, const std::string& path);
  /// A number within [lo, hi]; `what` names it in the message ("prior").
  std::optional<double> numberIn(const YAML::Node& node, const std::string& path, double lo,
                                 double hi);
  std::optional<long long> integer(const YAML::Node& node, const std::string& path);
  std::optional<bool> boolean(const YAML::Node& node, const std::string& path);
  std::optional<std::string> text(const YAML::Node& node, const std::string& path);
  /// A lower-case identifier: [a-z][a-z0-9_]*.
  std::optional<std::string> identifier(const YAML::Node& node, const std::string& path);
  /// A sequence of identifiers (a single identifier is not accepted).
  std::optional<std::vector<std::string>> identifierList(const YAML::Node& node,
                                                         const std::string& path);

 private:
  std::string file_;
  std::vector<Diagnostic>& diagnostics_;
};

/// `a.b` (or just `b` when `a` is empty).
std::string joinPath(const std::string& a, const std::string& b);
/// `a[3]`.
std::string indexPath(const std::string& a, size_t i);
/// A scalar's text for messages, shortened to 40 characters.
std::string quoteNode(const YAML::Node& node);
/// `s` with control characters escaped (`\n`, `\t`, `\x01`), so that every diagnostic
/// stays one line.
std::string oneLine(const std::string& s);

}  // namespace fclass

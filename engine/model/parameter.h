// Declared parameters (what a recognizer, relation or test accepts) and their values
// as given in a class or design-pattern file.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/units.h"
#include "engine/model/distribution.h"

namespace fclass {

enum class ParamType {
  kDistribution,  ///< any distribution kind, with units of `dimension`
  kQuantity,      ///< `{value: v, units: u}` only: a threshold with units of `dimension`
  kNumber,        ///< a plain dimensionless number within [min, max]
  kInteger,       ///< a whole number within [min, max]
  kBoolean,       ///< true / false
  kString,        ///< one of `choices`
};

/// "distribution", "quantity", "number", "integer", "boolean" or "string".
const char* paramTypeName(ParamType t);

/// A parameter as a component declares it in code (the one source of truth for
/// validation, defaults, documentation and the generated JSON Schemas).
struct ParamSpec {
  std::string name;
  ParamType type = ParamType::kNumber;
  Dimension dimension = Dimension::kNone;  ///< distributions and quantities
  std::string doc;                         ///< what it means and how it is used, with units
  /// The value used when a file does not set it; a parameter without default is required.
  std::optional<Distribution> default_distribution;  ///< distributions and quantities
  std::optional<double> default_number;              ///< numbers, integers, booleans (0/1)
  std::optional<std::string> default_string;         ///< strings
  double min = -1e300, max = 1e300;                  ///< numbers and integers, inclusive
  std::vector<std::string> choices;                  ///< strings

  bool hasDefault() const { return default_distribution || default_number || default_string; }

  static ParamSpec distribution(std::string name, Dimension d, std::string doc,
                                std::optional<Distribution> def = std::nullopt);
  static ParamSpec quantity(std::string name, Dimension d, double default_si, std::string doc);
  static ParamSpec number(std::string name, double def, double min, double max, std::string doc);
  static ParamSpec integer(std::string name, int def, int min, int max, std::string doc);
  static ParamSpec boolean(std::string name, bool def, std::string doc);
  static ParamSpec string(std::string name, std::string def, std::vector<std::string> choices,
                          std::string doc);
};

/// A parameter's value, validated against its spec. Quantities are distributions of
/// kind "value"; booleans and integers are stored in `number`.
struct ParamValue {
  ParamType type = ParamType::kNumber;
  Distribution distribution;
  double number = 0;
  std::string text;
  SourceLocation where;  ///< where it was written; empty file for defaults
};

/// Parameter values by name: every declared parameter, defaults filled in.
class ParamSet {
 public:
  void set(const std::string& name, ParamValue v) { values_[name] = std::move(v); }
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  /// The value of `name`; throws std::logic_error when the component did not declare it.
  const ParamValue& get(const std::string& name) const;
  const Distribution& distribution(const std::string& name) const;
  double number(const std::string& name) const;  ///< numbers, integers; quantity value (SI)
  bool boolean(const std::string& name) const;
  const std::string& text(const std::string& name) const;
  const std::map<std::string, ParamValue>& all() const { return values_; }

  /// Fills every declared parameter from its default (used for built-in fallbacks).
  static ParamSet defaults(const std::vector<ParamSpec>& specs);

 private:
  std::map<std::string, ParamValue> values_;
};

}  // namespace fclass

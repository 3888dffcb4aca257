#include "engine/model/parameter.h"

#include <stdexcept>

namespace fclass {

const char* paramTypeName(ParamType t) {
  switch (t) {
    case ParamType::kDistribution:
      return "distribution";
    case ParamType::kQuantity:
      return "quantity";
    case ParamType::kNumber:
      return "number";
    case ParamType::kInteger:
      return "integer";
    case ParamType::kBoolean:
      return "boolean";
    case ParamType::kString:
      return "string";
  }
  return "number";
}

ParamSpec ParamSpec::distribution(std::string name, Dimension d, std::string doc,
                                  std::optional<Distribution> def) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::kDistribution;
  s.dimension = d;
  s.doc = std::move(doc);
  if (def) def->dimension = d;
  s.default_distribution = std::move(def);
  return s;
}

ParamSpec ParamSpec::quantity(std::string name, Dimension d, double default_si, std::string doc) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::kQuantity;
  s.dimension = d;
  s.doc = std::move(doc);
  s.default_distribution = Distribution::value(default_si, d);
  return s;
}

ParamSpec ParamSpec::number(std::string name, double def, double min, double max, std::string doc) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::kNumber;
  s.doc = std::move(doc);
  s.default_number = def;
  s.min = min;
  s.max = max;
  return s;
}

ParamSpec ParamSpec::integer(std::string name, int def, int min, int max, std::string doc) {
  ParamSpec s = number(std::move(name), def, min, max, std::move(doc));
  s.type = ParamType::kInteger;
  return s;
}

ParamSpec ParamSpec::boolean(std::string name, bool def, std::string doc) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::kBoolean;
  s.doc = std::move(doc);
  s.default_number = def ? 1.0 : 0.0;
  return s;
}

ParamSpec ParamSpec::string(std::string name, std::string def, std::vector<std::string> choices,
                            std::string doc) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::kString;
  s.doc = std::move(doc);
  s.default_string = std::move(def);
  s.choices = std::move(choices);
  return s;
}

const ParamValue& ParamSet::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw std::logic_error("parameter '" + name + "' is not declared");
  return it->second;
}

const Distribution& ParamSet::distribution(const std::string& name) const {
  return get(name).distribution;
}

double ParamSet::number(const std::string& name) const {
  const ParamValue& v = get(name);
  if (v.type == ParamType::kQuantity || v.type == ParamType::kDistribution)
    return v.distribution.centre();
  return v.number;
}

bool ParamSet::boolean(const std::string& name) const { return get(name).number != 0.0; }

const std::string& ParamSet::text(const std::string& name) const { return get(name).text; }

ParamSet ParamSet::defaults(const std::vector<ParamSpec>& specs) {
  ParamSet out;
  for (const ParamSpec& s : specs) {
    if (!s.hasDefault()) continue;
    ParamValue v;
    v.type = s.type;
    if (s.default_distribution) v.distribution = *s.default_distribution;
    if (s.default_number) v.number = *s.default_number;
    if (s.default_string) v.text = *s.default_string;
    out.set(s.name, v);
  }
  return out;
}

}  // namespace fclass

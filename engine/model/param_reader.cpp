#include "engine/model/param_reader.h"

#include <cmath>
#include <cstdio>

#include "engine/core/registry.h"

namespace fclass {

namespace {

std::string unitsOf(Dimension d) {
  return std::string("a ") + dimensionName(d) + ": " + joinIds(unitSymbols(d));
}

std::string anArticle(Dimension d) {
  return d == Dimension::kArea || d == Dimension::kAngle ? "an " : "a ";
}

/// The unit examples in messages are written in: SI, but degrees for angles.
std::string exampleUnit(Dimension d) { return d == Dimension::kAngle ? "deg" : canonicalUnit(d); }

std::string unitsSuffix(Dimension d) {
  return d == Dimension::kNone ? std::string() : ", units: " + exampleUnit(d);
}

/// How to write a value of `spec`: its default for a quantity, a sample gaussian else.
std::string exampleOf(const ParamSpec& spec) {
  if (spec.type != ParamType::kQuantity || !spec.default_distribution)
    return "{gaussian: {mean: 0.45, sigma: 0.07}" + unitsSuffix(spec.dimension) + "}";
  const double si = spec.default_distribution->params.at(0);
  const double shown = spec.dimension == Dimension::kAngle ? si * 180.0 / M_PI : si;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", shown);
  return std::string("{value: ") + buf + unitsSuffix(spec.dimension) + "}";
}

}  // namespace

std::optional<Distribution> readDistribution(YamlReader& reader, const YAML::Node& node,
                                             const std::string& path, const ParamSpec& spec) {
  const bool quantity = spec.type == ParamType::kQuantity;
  const std::string example = exampleOf(spec);
  if (!node.IsMap()) {
    reader.error(node, path,
                 "expected " + std::string(quantity ? "a quantity" : "a distribution") +
                     " such as " + example + ", got " + quoteNode(node));
    return std::nullopt;
  }
  std::optional<YamlFields> fields = reader.mapping(node, path, {}, {});
  if (!fields) return std::nullopt;

  const YamlField* kind_field = nullptr;
  for (const YamlField& f : fields->items) {
    if (f.name == "units") continue;
    if (!distributionKinds().contains(f.name)) {
      reader.error(f.key, joinPath(path, f.name),
                   "unknown distribution '" + f.name + "'; expected one of: " +
                       joinIds(distributionKinds().ids()) + " (and units)");
      return std::nullopt;
    }
    if (kind_field) {
      reader.error(
          f.key, path,
          "a distribution has exactly one kind; got " + kind_field->name + " and " + f.name);
      return std::nullopt;
    }
    kind_field = &f;
  }
  if (!kind_field) {
    reader.error(
        node, path,
        "missing the distribution kind; expected one of: " + joinIds(distributionKinds().ids()));
    return std::nullopt;
  }
  const DistributionKind& kind = *distributionKinds().find(kind_field->name);
  if (quantity && kind.id != "value") {
    reader.error(kind_field->key, path,
                 "'" + spec.name + "' is a quantity (a threshold): write " + example);
    return std::nullopt;
  }

  // Units.
  double scale = 1.0;
  std::string unit_symbol = "1";
  const YamlField* units = fields->get("units");
  if (spec.dimension != Dimension::kNone) {
    if (!units) {
      reader.error(node, path, "missing 'units' (" + unitsOf(spec.dimension) + ")");
      return std::nullopt;
    }
  }
  if (units) {
    std::optional<std::string> sym = reader.text(units->value, joinPath(path, "units"));
    if (!sym) return std::nullopt;
    std::optional<Unit> u = findUnit(*sym);
    if (!u) {
      reader.error(units->value, joinPath(path, "units"),
                   "unknown unit '" + *sym + "'; known units: " + joinIds(allUnitSymbols()));
      return std::nullopt;
    }
    if (u->dimension != spec.dimension) {
      reader.error(units->value, joinPath(path, "units"),
                   "unit '" + *sym + "' measures " +
                       (u->dimension == Dimension::kNone ? std::string("plain numbers")
                                                         : dimensionName(u->dimension)) +
                       ", but '" + spec.name + "' is " + anArticle(spec.dimension) +
                       (spec.dimension == Dimension::kNone
                            ? std::string("plain number (omit units or write 1)")
                            : std::string(dimensionName(spec.dimension)) +
                                  " (units: " + joinIds(unitSymbols(spec.dimension)) + ")"));
      return std::nullopt;
    }
    scale = u->to_canonical;
    unit_symbol = *sym;
  }

  // Parameters of the kind, in SI.
  const std::string kpath = joinPath(path, kind.id);
  std::vector<double> values;
  const YAML::Node& v = kind_field->value;
  switch (kind.form) {
    case DistributionForm::kScalar: {
      std::optional<double> x = reader.number(v, kpath);
      if (!x) return std::nullopt;
      values.push_back(*x);
      break;
    }
    case DistributionForm::kList: {
      if (!v.IsSequence() || v.size() != kind.param_names.size()) {
        reader.error(v, kpath,
                     kind.id + " takes " + std::to_string(kind.param_names.size()) + " numbers [" +
                         joinIds(kind.param_names) + "], got " +
                         (v.IsSequence() ? std::to_string(v.size()) : quoteNode(v)));
        return std::nullopt;
      }
      for (size_t i = 0; i < v.size(); ++i) {
        std::optional<double> x = reader.number(v[i], indexPath(kpath, i));
        if (!x) return std::nullopt;
        values.push_back(*x);
      }
      break;
    }
    case DistributionForm::kMap: {
      std::optional<YamlFields> kf = reader.mapping(v, kpath, kind.param_names, kind.param_names);
      if (!kf || kf->items.size() != kind.param_names.size()) return std::nullopt;
      for (const std::string& pname : kind.param_names) {
        const YamlField* f = kf->get(pname);
        std::optional<double> x = reader.number(f->value, joinPath(kpath, pname));
        if (!x) return std::nullopt;
        values.push_back(*x);
      }
      break;
    }
  }
  for (double& x : values) x *= scale;
  const std::string why = kind.check(values);
  if (!why.empty()) {
    // Report in the units the author wrote.
    std::vector<double> written = values;
    for (double& x : written) x /= scale;
    std::string message = kind.check(written);
    if (message.empty()) message = why;  // the units' scaling rounded the problem away
    // A message about one named parameter ("sigma must be > 0") points at that value.
    if (kind.form == DistributionForm::kMap)
      for (const std::string& pname : kind.param_names)
        if (message.rfind(pname + " ", 0) == 0) {
          for (auto it = v.begin(); it != v.end(); ++it)
            if (it->first.Scalar() == pname) {
              reader.error(it->second, joinPath(kpath, pname), message);
              return std::nullopt;
            }
        }
    reader.error(v, kpath, message);
    return std::nullopt;
  }
  Distribution d;
  d.kind = kind.id;
  d.params = values;
  d.dimension = spec.dimension;
  d.unit = unit_symbol;
  return d;
}

ParamSet readParams(YamlReader& reader, const YAML::Node* node, const std::string& path,
                    const std::vector<ParamSpec>& specs, const std::string& owner) {
  ParamSet out = ParamSet::defaults(specs);
  std::vector<std::string> names;
  for (const ParamSpec& s : specs) names.push_back(s.name);
  std::optional<YamlFields> fields;
  if (node) {
    if (!node->IsMap() && !node->IsNull()) {
      reader.error(*node, path, "expected a mapping of parameters, got " + quoteNode(*node));
    } else if (node->IsMap()) {
      // Unknown names get a message naming the owner's parameters.
      YamlFields all;
      fields = reader.mapping(*node, path, {}, {});
      if (fields) {
        for (const YamlField& f : fields->items) {
          bool declared = false;
          for (const std::string& n : names) declared = declared || n == f.name;
          if (!declared) {
            reader.error(f.key, joinPath(path, f.name),
                         owner + " has no parameter '" + f.name + "'; its parameters: " +
                             (names.empty() ? std::string("(none)") : joinIds(names)));
            continue;
          }
          all.items.push_back(f);
        }
        fields = all;
      }
    }
  }
  for (const ParamSpec& spec : specs) {
    const YamlField* f = fields ? fields->get(spec.name) : nullptr;
    if (!f) {
      if (!spec.hasDefault())
        reader.error(node ? reader.at(*node) : SourceLocation{reader.file(), 0, 0}, path,
                     "missing required parameter '" + spec.name + "' of " + owner);
      continue;
    }
    const std::string ppath = joinPath(path, spec.name);
    ParamValue value;
    value.type = spec.type;
    value.where = reader.at(f->value);
    switch (spec.type) {
      case ParamType::kDistribution:
      case ParamType::kQuantity: {
        std::optional<Distribution> d = readDistribution(reader, f->value, ppath, spec);
        if (!d) continue;
        value.distribution = *d;
        break;
      }
      case ParamType::kNumber: {
        std::optional<double> x = reader.numberIn(f->value, ppath, spec.min, spec.max);
        if (!x) continue;
        value.number = *x;
        break;
      }
      case ParamType::kInteger: {
        std::optional<long long> x = reader.integer(f->value, ppath);
        if (!x) continue;
        if (*x < spec.min || *x > spec.max) {
          reader.error(f->value, ppath,
                       "must be within [" + std::to_string(static_cast<long long>(spec.min)) +
                           ", " + std::to_string(static_cast<long long>(spec.max)) + "], got " +
                           std::to_string(*x));
          continue;
        }
        value.number = static_cast<double>(*x);
        break;
      }
      case ParamType::kBoolean: {
        std::optional<bool> b = reader.boolean(f->value, ppath);
        if (!b) continue;
        value.number = *b ? 1.0 : 0.0;
        break;
      }
      case ParamType::kString: {
        std::optional<std::string> s = reader.text(f->value, ppath);
        if (!s) continue;
        bool ok = spec.choices.empty();
        for (const std::string& c : spec.choices) ok = ok || c == *s;
        if (!ok) {
          reader.error(f->value, ppath, "'" + *s + "' is not one of: " + joinIds(spec.choices));
          continue;
        }
        value.text = *s;
        break;
      }
    }
    out.set(spec.name, value);
  }
  return out;
}

}  // namespace fclass

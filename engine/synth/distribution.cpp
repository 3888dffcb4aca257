#include "engine/synth/distribution.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/core/error.h"

namespace fclass::synth {

double Distribution::sample(Rng& rng) const {
  const double u1 = rng.uniform01();
  const double u2 = rng.uniform01();
  switch (kind) {
    case Kind::kConstant:
      return a;
    case Kind::kUniform:
      return a + (b - a) * u1;
    case Kind::kGaussian: {
      // Box–Muller from the two draws, clamped to ±3 sigma.
      const double z = std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(2.0 * M_PI * u2);
      return a + b * std::clamp(z, -3.0, 3.0);
    }
    case Kind::kChoice: {
      const auto i = std::min(choices.size() - 1, static_cast<size_t>(u1 * choices.size()));
      return choices[i];
    }
  }
  return a;
}

double Distribution::lowest() const {
  switch (kind) {
    case Kind::kUniform:
      return a;
    case Kind::kGaussian:
      return a - 3 * b;
    case Kind::kChoice:
      return *std::min_element(choices.begin(), choices.end());
    default:
      return a;
  }
}

double Distribution::highest() const {
  switch (kind) {
    case Kind::kUniform:
      return b;
    case Kind::kGaussian:
      return a + 3 * b;
    case Kind::kChoice:
      return *std::max_element(choices.begin(), choices.end());
    default:
      return a;
  }
}

std::string Distribution::str() const {
  std::ostringstream os;
  switch (kind) {
    case Kind::kConstant:
      os << a;
      break;
    case Kind::kUniform:
      os << "uniform[" << a << ", " << b << "]";
      break;
    case Kind::kGaussian:
      os << "gaussian(" << a << ", " << b << ")";
      break;
    case Kind::kChoice:
      os << "choice{";
      for (size_t i = 0; i < choices.size(); ++i) os << (i ? ", " : "") << choices[i];
      os << "}";
      break;
  }
  return os.str();
}

namespace {

[[noreturn]] void fail(const YAML::Node& node, const std::string& file, const std::string& key,
                       const std::string& message) {
  const YAML::Mark m = node.Mark();
  throw InputError(std::vector<Diagnostic>{
      {{file, m.is_null() ? 0 : m.line + 1, m.is_null() ? 0 : m.column + 1}, key, message}});
}

double number(const YAML::Node& node, const std::string& file, const std::string& key) {
  if (!node.IsScalar()) fail(node, file, key, "expected a number");
  try {
    const double v = node.as<double>();
    if (!std::isfinite(v)) fail(node, file, key, "expected a finite number");
    return v;
  } catch (const YAML::Exception&) {
    fail(node, file, key, "expected a number, got '" + node.Scalar() + "'");
  }
}

}  // namespace

Distribution Distribution::parse(const YAML::Node& node, const std::string& file,
                                 const std::string& key) {
  if (node.IsScalar()) return constant(number(node, file, key));
  if (!node.IsMap() || node.size() != 1) {
    fail(node, file, key,
         "expected a number or one of {uniform: [lo, hi]}, {gaussian: {mean, sigma}}, "
         "{choice: [...]}");
  }
  YAML::Node kind_node, v;
  for (const auto& kv : node) {  // exactly one entry
    kind_node = kv.first;
    v = kv.second;
  }
  const std::string kind = kind_node.as<std::string>();
  if (kind == "uniform") {
    if (!v.IsSequence() || v.size() != 2) fail(v, file, key + ".uniform", "expected [lo, hi]");
    const double lo = number(v[0], file, key + ".uniform");
    const double hi = number(v[1], file, key + ".uniform");
    if (lo > hi) fail(v, file, key + ".uniform", "lo must not exceed hi");
    return uniform(lo, hi);
  }
  if (kind == "gaussian") {
    if (!v.IsMap()) fail(v, file, key + ".gaussian", "expected {mean: m, sigma: s}");
    for (const auto& kv : v) {
      const std::string k = kv.first.as<std::string>();
      if (k != "mean" && k != "sigma") {
        fail(kv.first, file, key + ".gaussian." + k, "unknown key (expected mean, sigma)");
      }
    }
    if (!v["mean"] || !v["sigma"]) fail(v, file, key + ".gaussian", "needs mean and sigma");
    Distribution d{Kind::kGaussian,
                   number(v["mean"], file, key + ".gaussian.mean"),
                   number(v["sigma"], file, key + ".gaussian.sigma"),
                   {}};
    if (!(d.b > 0)) fail(v["sigma"], file, key + ".gaussian.sigma", "sigma must be > 0");
    return d;
  }
  if (kind == "choice") {
    if (!v.IsSequence() || v.size() == 0) {
      fail(v, file, key + ".choice", "expected a non-empty list");
    }
    Distribution d{Kind::kChoice, 0, 0, {}};
    for (const auto& c : v) d.choices.push_back(number(c, file, key + ".choice"));
    return d;
  }
  fail(kind_node, file, key,
       "unknown distribution '" + kind + "' (known: choice, gaussian, uniform)");
}

}  // namespace fclass::synth

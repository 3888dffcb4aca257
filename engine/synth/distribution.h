// Random values for recipe parameters: constants, uniform, gaussian and choices.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "engine/scanner/rng.h"

namespace fclass::synth {

/// One recipe value drawn anew for every generated object. YAML forms:
/// `0.45` (constant), `{uniform: [lo, hi]}`, `{gaussian: {mean: m, sigma: s}}` (drawn
/// within mean ± 3 sigma) and `{choice: [a, b, ...]}` (each equally likely).
struct Distribution {
  enum class Kind { kConstant, kUniform, kGaussian, kChoice };
  Kind kind = Kind::kConstant;
  double a = 0.0;  ///< constant value, uniform lo, gaussian mean
  double b = 0.0;  ///< uniform hi, gaussian sigma
  std::vector<double> choices;

  static Distribution constant(double v) { return {Kind::kConstant, v, 0.0, {}}; }
  static Distribution uniform(double lo, double hi) { return {Kind::kUniform, lo, hi, {}}; }

  /// Draws one value. Always consumes exactly two numbers from `rng`, whatever the kind,
  /// so that changing one parameter's distribution does not shift the others.
  double sample(Rng& rng) const;
  /// The smallest and largest value sample() can return.
  double lowest() const;
  double highest() const;
  /// "0.45", "uniform[0.42, 0.48]", "gaussian(0.45, 0.02)", "choice{3, 4}".
  std::string str() const;

  /// Parses `node`; throws fclass::InputError "file:line:col: key: message" on a bad form
  /// (unknown kind, lo > hi, sigma <= 0, empty choice, non-numbers).
  static Distribution parse(const YAML::Node& node, const std::string& file,
                            const std::string& key);
};

}  // namespace fclass::synth

// Constraint distributions: the values of recognizer, relation and test parameters.
//
// A distribution describes which measured values of a property conform to a class:
// `{gaussian: {mean: 0.45, sigma: 0.07}, units: m}`, `{uniform: [0.3, 0.65], units: m}`,
// `{trapezoid: [z1, n1, n2, z2], units: m}` or `{value: 0.30, units: m}`. Parameters
// are stored in SI units (see core/units.h); a matching grade in [0, 1] measures the
// conformance of a measured SI value (paper section 4.3.3).
#pragma once

#include <string>
#include <vector>

#include "engine/core/registry.h"
#include "engine/core/units.h"

namespace fclass {

/// How a distribution kind is written in YAML.
enum class DistributionForm {
  kMap,     ///< {gaussian: {mean: …, sigma: …}}: named parameters
  kList,    ///< {uniform: [a, b]}: positional parameters
  kScalar,  ///< {value: v}: one number
};

/// One kind of distribution, registered by id ("gaussian", "uniform", …).
struct DistributionKind {
  std::string id;
  std::string doc;
  DistributionForm form = DistributionForm::kList;
  std::vector<std::string> param_names;  ///< in YAML order (names used in messages)
  /// Checks SI parameters; returns an empty string when valid, else the reason.
  std::string (*check)(const std::vector<double>& p) = nullptr;
  /// Conformance of `x` (SI) in [0, 1].
  double (*grade)(const std::vector<double>& p, double x) = nullptr;
  /// A representative value: the mean, the centre of the support, the value.
  double (*centre)(const std::vector<double>& p) = nullptr;
  /// Smallest and largest values with a non-zero grade (±3σ for a gaussian).
  double (*lower)(const std::vector<double>& p) = nullptr;
  double (*upper)(const std::vector<double>& p) = nullptr;
};

/// The distribution kinds, by id.
const Registry<DistributionKind>& distributionKinds();

/// A distribution with its parameters in SI units.
struct Distribution {
  std::string kind;            ///< id in distributionKinds()
  std::vector<double> params;  ///< SI, in the kind's param_names order
  Dimension dimension = Dimension::kNone;
  std::string unit = "1";  ///< as written in YAML (for messages and echoing)

  /// Conformance of a measured SI value, in [0, 1]; 0 for NaN.
  double grade(double x_si) const;
  double centre() const;
  double lower() const;
  double upper() const;

  static Distribution gaussian(double mean, double sigma, Dimension d = Dimension::kNone);
  static Distribution uniform(double lo, double hi, Dimension d = Dimension::kNone);
  static Distribution trapezoid(double z1, double n1, double n2, double z2,
                                Dimension d = Dimension::kNone);
  static Distribution value(double v, Dimension d = Dimension::kNone);
};

}  // namespace fclass

// Design patterns (paper section 3.3): the popular realizations of one generic
// functional part, with priors, as loaded from design_patterns/<generic_part>.yaml.
#pragma once

#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/model/parameter.h"

namespace fclass {

struct DesignPattern {
  std::string name;         ///< e.g. "four_legs"
  std::string realization;  ///< id of one of the recognizer's realizations, e.g. "legs"
  double prior = 0;         ///< P(pattern | part exists); a set's priors sum to 1
  ParamSet params;          ///< the realization's parameters, defaults filled in
  std::string description;
  SourceLocation where;
};

struct DesignPatternSet {
  std::string generic_part;  ///< recognizer id, e.g. "support_to_ground"
  std::string description;
  std::vector<DesignPattern> patterns;  ///< in file order (the priority order)
  SourceLocation where;

  const DesignPattern* find(const std::string& name) const;
  std::vector<std::string> names() const;
};

}  // namespace fclass

#include "engine/search/utility.h"

#include <limits>

namespace fclass {

double futileWork(double p_plus, double work_per_realization, double realizations) {
  return (1.0 - 0.5 * p_plus) * work_per_realization * realizations;
}

double utility(double p_plus, double work_per_realization, double realizations) {
  const double w = futileWork(p_plus, work_per_realization, realizations);
  return w > 0.0 ? 1.0 / w : std::numeric_limits<double>::max();
}

}  // namespace fclass

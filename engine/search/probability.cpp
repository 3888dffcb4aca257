#include "engine/search/probability.h"

namespace fclass {

double posterior(const Likelihoods& l, double prior) {
  const double a = l.plus * prior;
  const double b = l.minus * (1.0 - prior);
  if (a + b <= 0.0) return prior;
  return a / (a + b);
}

}  // namespace fclass

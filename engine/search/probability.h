// The probability of a class given a partial hypothesis (paper section 3.5, eq. 3–5).
#pragma once

namespace fclass {

/// L+ = P(V_H | R+) and L− = P(V_H | R−) of a partial hypothesis H; both start at 1
/// for the empty hypothesis.
struct Likelihoods {
  double plus = 1.0;
  double minus = 1.0;

  /// Eq. 4–5: multiplies in the evidence of one more hypothesis or relation,
  /// P(V | R+) and P(V | R−).
  Likelihoods with(double p_given_class, double p_given_not_class) const {
    return {plus * p_given_class, minus * p_given_not_class};
  }
};

/// Eq. 3: P+ = L+·P(R+) / (L+·P(R+) + L−·(1 − P(R+))). Returns the prior when both
/// likelihoods vanish (no evidence either way).
double posterior(const Likelihoods& l, double prior);

}  // namespace fclass

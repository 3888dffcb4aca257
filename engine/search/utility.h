// Utility of exploring a functional part next (paper section 3.5, eq. 1–2).
#pragma once

namespace fclass {

/// Eq. 1: expected futile work W_futile = (1 − P+/2) · W_r · n_h, where P+ is the
/// probability of the class under the current partial hypothesis, W_r the expected
/// work per realization of the part and n_h the expected number of its realizations.
double futileWork(double p_plus, double work_per_realization, double realizations);

/// Eq. 2: U = 1 / W_futile; parts with no expected work get the largest utility.
double utility(double p_plus, double work_per_realization, double realizations);

}  // namespace fclass

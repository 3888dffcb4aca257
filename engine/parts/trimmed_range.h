// Robust extents: the range of a set of values with a small fraction cut off at each end.
#pragma once

#include <utility>
#include <vector>

namespace fclass {

/// [lo, hi] of `values` without the `trim` fraction (0 <= trim < 0.5) of the count at each
/// end: lo is the k-th smallest and hi the k-th largest value, k = floor(trim · n).
/// {0, 0} for no values. Takes its copy by value: it reorders it.
std::pair<double, double> trimmedRange(std::vector<double> values, double trim);

}  // namespace fclass

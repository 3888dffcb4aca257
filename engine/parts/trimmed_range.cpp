#include "engine/parts/trimmed_range.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace fclass {

std::pair<double, double> trimmedRange(std::vector<double> v, double trim) {
  if (v.empty()) return {0, 0};
  const size_t k = std::min(static_cast<size_t>(std::floor(trim * v.size())), v.size() - 1);
  const size_t k_hi = v.size() - 1 - k;
  if (k_hi < k) {  // trim beyond the middle
    std::sort(v.begin(), v.end());
    return {v[k], v[k_hi]};
  }
  // Two selections instead of a sort: the k-th smallest and the k-th largest.
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  const double lo = v[k];
  if (k_hi > k)
    std::nth_element(v.begin() + static_cast<std::ptrdiff_t>(k) + 1,
                     v.begin() + static_cast<std::ptrdiff_t>(k_hi), v.end());
  return {lo, v[k_hi]};
}

}  // namespace fclass

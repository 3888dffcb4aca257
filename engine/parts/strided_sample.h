// Deterministic thinning of a list (point indices, points, normals) to a bounded size:
// the fits and shape measures of large parts work on an evenly spread subset.
#pragma once

#include <cstddef>
#include <vector>

namespace fclass {

/// The elements of `v` at positions floor(i · size / max_count), i = 0 … max_count − 1
/// (the first element always kept, the rest evenly strided), or all of `v` when it has
/// at most `max_count` elements. Same input, same subset: no randomness.
template <class T>
std::vector<T> stridedSample(const std::vector<T>& v, int max_count) {
  if (max_count < 0 || v.size() <= static_cast<size_t>(max_count)) return v;
  std::vector<T> out;
  out.reserve(static_cast<size_t>(max_count));
  const double stride = static_cast<double>(v.size()) / max_count;
  for (int i = 0; i < max_count; ++i) out.push_back(v[static_cast<size_t>(i * stride)]);
  return out;
}

}  // namespace fclass

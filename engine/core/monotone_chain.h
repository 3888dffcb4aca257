// Andrew's monotone chain: the convex hull of points already sorted, for any point type
// and exact or tolerant turn test (the integer pixel hulls of the low level, the metric
// footprints of part geometry).
#pragma once

#include <cstddef>
#include <vector>

namespace fclass {

/// The strict corners of the convex hull of `sorted` (ascending by first, then second
/// coordinate; no duplicates), counter-clockwise from its first point. `turn(o, a, b)` is
/// twice the signed area of the triangle o, a, b (> 0: o → a → b turns counter-clockwise);
/// a corner whose turn is at most `collinear` is dropped (0 for exact coordinates, a small
/// positive margin for rounded ones). Fewer than 3 points are returned as they are.
template <class Point, class Turn, class Scalar>
std::vector<Point> monotoneChain(const std::vector<Point>& sorted, Turn turn, Scalar collinear) {
  if (sorted.size() < 3) return sorted;
  std::vector<Point> hull(2 * sorted.size());
  std::size_t k = 0;
  // Lower hull left to right...
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    while (k >= 2 && turn(hull[k - 2], hull[k - 1], sorted[i]) <= collinear) --k;
    hull[k++] = sorted[i];
  }
  // ... then the upper hull back, never popping into the lower one.
  for (std::size_t i = sorted.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && turn(hull[k - 2], hull[k - 1], sorted[i - 1]) <= collinear) --k;
    hull[k++] = sorted[i - 1];
  }
  hull.resize(k - 1);  // the last point repeats the first
  return hull;
}

}  // namespace fclass

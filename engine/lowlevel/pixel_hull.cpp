#include "engine/lowlevel/pixel_hull.h"

#include <algorithm>
#include <climits>
#include <cstdlib>

#include "engine/core/monotone_chain.h"

namespace fclass {

std::vector<Pixel> pixelHull(int width, const std::vector<int>& idx) {
  if (idx.empty() || width <= 0) return {};
  long u_min = LONG_MAX, u_max = LONG_MIN;
  for (int i : idx) {
    const long u = i % width;
    u_min = std::min(u_min, u);
    u_max = std::max(u_max, u);
  }
  // Corner columns u_min .. u_max + 1: their lowest and highest corner rows. Corners
  // between them lie on the segment joining them, never a strict hull corner.
  const size_t columns = static_cast<size_t>(u_max - u_min + 2);
  std::vector<long> low(columns, LONG_MAX), high(columns, LONG_MIN);
  for (int i : idx) {
    const long u = i % width, v = i / width;
    for (size_t c = static_cast<size_t>(u - u_min); c <= static_cast<size_t>(u - u_min + 1); ++c) {
      low[c] = std::min(low[c], v);
      high[c] = std::max(high[c], v + 1);
    }
  }
  std::vector<Pixel> pts;  // ascending (u, v), as the monotone chain needs
  pts.reserve(2 * columns);
  for (size_t c = 0; c < columns; ++c) {
    if (low[c] == LONG_MAX) continue;  // no pixel touches this column
    const long u = u_min + static_cast<long>(c);
    pts.push_back({u, low[c]});
    pts.push_back({u, high[c]});  // high ≥ low + 1
  }
  return monotoneChain(pts, turn, 0L);  // collinear corners dropped
}

double hullArea(const std::vector<Pixel>& hull) {
  long twice = 0;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Pixel& a = hull[i];
    const Pixel& b = hull[(i + 1) % hull.size()];
    twice += a.first * b.second - b.first * a.second;
  }
  return std::abs(static_cast<double>(twice)) / 2;
}

}  // namespace fclass

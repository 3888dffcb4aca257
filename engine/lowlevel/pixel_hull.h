// The convex outline of a set of image pixels, for the low-level steps that judge how
// compact a piece looks in the image (cluster refinement's outline fill).
#pragma once

#include <utility>
#include <vector>

namespace fclass {

/// An image point in pixel-corner coordinates (u, v): pixel (u, v) is the unit square
/// [u, u + 1] × [v, v + 1].
using Pixel = std::pair<long, long>;

/// Twice the signed area of the triangle (o, a, b): > 0 when o → a → b turns
/// counter-clockwise in (u, v).
inline long turn(const Pixel& o, const Pixel& a, const Pixel& b) {
  return (a.first - o.first) * (b.second - o.second) - (a.second - o.second) * (b.first - o.first);
}

/// Convex hull of the pixel squares of `idx` (pixel indices v·width + u, each ≥ 0): its
/// strict corners, counter-clockwise in (u, v) from the smallest (u, then v). Empty for no
/// pixels. Linear in the pixels plus the hull's column span: only each corner column's
/// lowest and highest corner can be a hull corner.
std::vector<Pixel> pixelHull(int width, const std::vector<int>& idx);

/// Area (px²) of a convex polygon given by its corners in order.
double hullArea(const std::vector<Pixel>& hull);

}  // namespace fclass

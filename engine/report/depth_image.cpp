#include "engine/report/depth_image.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

namespace fclass {

Rgb depthColor(double t) {
  // Control colours, near to far.
  static const double stops[][3] = {
      {255, 236, 120}, {250, 150, 40}, {220, 50, 60}, {140, 30, 130}, {40, 30, 110}};
  constexpr int n = 5;
  t = std::clamp(std::isfinite(t) ? t : 1.0, 0.0, 1.0) * (n - 1);
  const int i = std::min(n - 2, static_cast<int>(t));
  const double f = t - i;
  auto mix = [&](int c) {
    return static_cast<std::uint8_t>(std::lround(stops[i][c] * (1 - f) + stops[i + 1][c] * f));
  };
  return {mix(0), mix(1), mix(2)};
}

namespace {

// Unit normal at grid point (u, v) from the points `k` pixels to either side (a wide
// baseline averages out sensor noise); the zero vector when one of them is a hole.
Eigen::Vector3f gridNormal(const Scan& scan, int u, int v, int k) {
  auto at = [&](int x, int y) {
    x = std::clamp(x, 0, scan.width - 1);
    y = std::clamp(y, 0, scan.height - 1);
    return scan.points[static_cast<size_t>(y) * scan.width + x];
  };
  const Eigen::Vector3f l = at(u - k, v), r = at(u + k, v), t = at(u, v - k), b = at(u, v + k);
  if (Scan::isHole(l) || Scan::isHole(r) || Scan::isHole(t) || Scan::isHole(b)) {
    return Eigen::Vector3f::Zero();
  }
  const Eigen::Vector3f n = (r - l).cross(b - t);
  const float len = n.norm();
  return len > 0 ? Eigen::Vector3f(n / len) : Eigen::Vector3f::Zero();
}

}  // namespace

RgbImage depthImage(const Scan& scan, int max_width) {
  if (!scan.organized() || scan.width <= 0 || max_width <= 0) return RgbImage(1, 1);
  // The colour range comes from the central half of the image, where the subject of a
  // scan usually is, so that a far-reaching floor does not wash it out.
  std::vector<float> depths;
  for (int v = scan.height / 4; v < scan.height - scan.height / 4; ++v) {
    for (int u = scan.width / 4; u < scan.width - scan.width / 4; ++u) {
      const auto& p = scan.points[static_cast<size_t>(v) * scan.width + u];
      if (!Scan::isHole(p)) depths.push_back(p.z());
    }
  }
  if (depths.empty()) {
    for (const auto& p : scan.points) {
      if (!Scan::isHole(p)) depths.push_back(p.z());
    }
  }
  const int step = std::max(1, (scan.width + max_width - 1) / max_width);
  const int w = (scan.width + step - 1) / step, h = (scan.height + step - 1) / step;
  RgbImage img(w, h);
  if (depths.empty()) return img;
  const size_t lo_i = depths.size() / 100, hi_i = depths.size() - 1 - depths.size() / 100;
  std::nth_element(depths.begin(), depths.begin() + static_cast<long>(lo_i), depths.end());
  const double lo = depths[lo_i];
  std::nth_element(depths.begin(), depths.begin() + static_cast<long>(hi_i), depths.end());
  const double hi = std::max(static_cast<double>(depths[hi_i]), lo + 1e-6);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      float best = INFINITY;
      int bu = 0, bv = 0;
      for (int v = y * step; v < std::min(scan.height, (y + 1) * step); ++v) {
        for (int u = x * step; u < std::min(scan.width, (x + 1) * step); ++u) {
          const auto& p = scan.points[static_cast<size_t>(v) * scan.width + u];
          if (!Scan::isHole(p) && p.z() < best) {
            best = p.z();
            bu = u;
            bv = v;
          }
        }
      }
      if (!std::isfinite(best)) continue;
      const Rgb c = depthColor((best - lo) / (hi - lo));
      // Lambert-like shading with the light at the sensor: surfaces facing it are bright.
      const Eigen::Vector3f n = gridNormal(scan, bu, bv, 3 * step);
      const Eigen::Vector3f& p = scan.points[static_cast<size_t>(bv) * scan.width + bu];
      const float facing = n.isZero() ? 0.5f : std::abs(n.dot(p.normalized()));
      const float shade = 0.6f + 0.4f * facing;
      auto dim = [shade](std::uint8_t v) {
        return static_cast<std::uint8_t>(std::lround(v * shade));
      };
      img.set(x, y, dim(c.r), dim(c.g), dim(c.b));
    }
  }
  return img;
}

}  // namespace fclass

#include "engine/parts/pixel_footprint.h"

#include <algorithm>
#include <cmath>

#include "engine/lowlevel/neighbourhood.h"

namespace fclass {
namespace {

/// Fewest returns among a hole pixel's 8 neighbours for its footprint to count as the
/// surface's: a pixel lost to a random dropout inside a surface has 8 seen neighbours at
/// no loss and 4.8 on average at 40 % loss (at least 4 for 83 % of them); a hole's rim
/// along a straight edge has 3, and a pixel in a lost patch fewer.
constexpr int kMinHoleNeighbours = 4;

/// Adds to `point_area` (m², local point index) the footprints of the scan's holes lying
/// inside seen surfaces: every hole pixel with at least kMinHoleNeighbours returns among
/// its 8 neighbours, all within the depth-jump threshold at their range of their median
/// depth (one surface, not an edge's shadow between a near and a far one), gives the mean
/// of their footprints to them in equal shares. A surface's area then does not shrink
/// with the returns the sensor lost on it (dark, specular or grazing spots, random
/// dropouts).
void creditHoles(const Scan& scan, const std::vector<int>& local_of, double jump_base,
                 double jump_factor, std::vector<double>& point_area) {
  const int W = scan.width, H = scan.height;
  const std::vector<double> own = point_area;  // the shares go by the pixels' own footprints
  std::vector<int> seen;
  std::vector<double> depth;
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      if (scan.points[size_t(v) * W + u].allFinite()) continue;
      seen.clear();
      depth.clear();
      for (int dv = -1; dv <= 1; ++dv)
        for (int du = -1; du <= 1; ++du) {
          const int uu = u + du, vv = v + dv;
          if ((du == 0 && dv == 0) || uu < 0 || vv < 0 || uu >= W || vv >= H) continue;
          const int q = vv * W + uu;
          if (!scan.points[q].allFinite()) continue;
          seen.push_back(q);
          depth.push_back(scan.points[q].z());
        }
      if (int(seen.size()) < kMinHoleNeighbours) continue;
      std::nth_element(depth.begin(), depth.begin() + depth.size() / 2, depth.end());
      const double median = depth[depth.size() / 2];
      const double jump = depthThreshold(jump_base, jump_factor, median);
      bool one_surface = true;
      double footprint = 0;
      int objects = 0;
      for (int q : seen) {
        one_surface = one_surface && std::abs(scan.points[q].z() - median) <= jump;
        if (local_of[q] >= 0) {
          footprint += own[local_of[q]];
          ++objects;
        }
      }
      if (!one_surface || objects == 0) continue;
      // The hole's footprint, as its seen neighbours' mean, shared among all of them.
      const double share = footprint / objects / double(seen.size());
      for (int q : seen)
        if (local_of[q] >= 0) point_area[local_of[q]] += share;
    }
}

}  // namespace

std::vector<double> pixelFootprints(const Scan& scan, const std::vector<Eigen::Vector3f>& normals,
                                    const PinholeIntrinsics& k, const std::vector<int>& scan_index,
                                    const std::vector<int>& local_of, double jump_base,
                                    double jump_factor) {
  std::vector<double> area(scan_index.size());
  for (size_t i = 0; i < scan_index.size(); ++i) {
    const Eigen::Vector3d p = scan.points[scan_index[i]].cast<double>();
    const Eigen::Vector3f& n = normals[scan_index[i]];
    const double cosi = n.allFinite() ? std::abs(n.cast<double>().dot(p.normalized())) : 1.0;
    area[i] = p.z() * p.z() / (k.fx * k.fy) / std::max(cosi, 0.25);
  }
  if (scan.organized()) creditHoles(scan, local_of, jump_base, jump_factor, area);
  return area;
}

}  // namespace fclass

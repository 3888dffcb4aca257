#include "engine/lowlevel/region_growing.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/core/scatter.h"
#include "engine/lowlevel/jump_edges.h"
#include "engine/lowlevel/level_face_splitting.h"
#include "engine/lowlevel/stick_splitting.h"

namespace fclass {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

std::vector<Region> growRegions(const Scan& scan, const std::vector<float>& ranges,
                                const NormalField& field, const std::vector<std::uint8_t>& flags,
                                const std::vector<int>& cluster_of, const Neighbourhood& neighbours,
                                const LowLevelOptions& options, const Eigen::Vector3f* up,
                                std::vector<int>* region_of_out) {
  const int n = static_cast<int>(scan.points.size());
  std::vector<int>& label = *region_of_out;
  label.assign(n, -1);
  const float cos_smooth = static_cast<float>(std::cos(options.smooth_angle_deg * kPi / 180));
  const float cos_crease = static_cast<float>(std::cos(options.crease_angle_deg * kPi / 180));
  auto hasNormal = [&](int i) { return std::isfinite(field.normals[i].x()); };
  auto continuous = [&](int i, int j, int steps) {
    return cluster_of[j] == cluster_of[i] && !isDepthJump(options, ranges[i], ranges[j], steps);
  };
  auto within = [&](int i, int j, float cos_max) {
    return hasNormal(i) && hasNormal(j) && field.normals[i].dot(field.normals[j]) >= cos_max;
  };

  std::vector<int> queue;
  queue.reserve(n);
  std::vector<int> sizes;
  // 1. Cores between edges.
  auto grow = [&](bool respect_edges) {
    for (int s = 0; s < n; ++s) {
      if (label[s] >= 0 || cluster_of[s] < 0 || !hasNormal(s)) continue;
      if (respect_edges && flags[s]) continue;
      const int id = static_cast<int>(sizes.size());
      sizes.push_back(0);
      queue.clear();
      queue.push_back(s);
      label[s] = id;
      for (std::size_t head = 0; head < queue.size(); ++head) {
        const int i = queue[head];
        ++sizes[id];
        neighbours.forEachDirect(i, [&](int j, int steps) {
          if (label[j] >= 0 || cluster_of[j] < 0) return;
          if (respect_edges && flags[j]) return;
          // Edge points' normals are smeared over their window (a thin part, a noisy
          // surface): among them only a fold steeper than a crease stops growth.
          if (!continuous(i, j, steps) || !within(i, j, respect_edges ? cos_smooth : cos_crease))
            return;
          label[j] = id;
          queue.push_back(j);
        });
      }
    }
  };
  auto dissolveSmall = [&] {
    for (int i = 0; i < n; ++i)
      if (label[i] >= 0 && sizes[label[i]] < options.min_region_points) label[i] = -1;
  };
  // Breadth-first dilation of the labelled points. Bounded: a point joins only within
  // twice its normal window radius (hops) of a labelled point — a crease smears over
  // one window radius either side (twice leaves room for noise and dropouts), so wider edge areas
  // (a thin part whose every window spans its own sides) are not swallowed by the region next to
  // them but grown on their own in step 4.
  std::vector<int> hops;
  auto dilate = [&](bool bounded) {
    queue.clear();
    hops.assign(bounded ? n : 0, 0);
    for (int i = 0; i < n; ++i)
      if (label[i] >= 0) queue.push_back(i);
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const int i = queue[head];
      neighbours.forEachDirect(i, [&](int j, int steps) {
        if (label[j] >= 0 || cluster_of[j] < 0 || !continuous(i, j, steps)) return;
        if (bounded) {
          const int reach = 2 * (field.window.empty() || field.window[j] == 0
                                     ? options.normal_max_window
                                     : static_cast<int>(field.window[j]));
          if (hops[i] + 1 > reach) return;
          hops[j] = hops[i] + 1;
        }
        label[j] = label[i];
        queue.push_back(j);
      });
    }
  };
  grow(true);
  dissolveSmall();
  dilate(true);
  // 4. Islands no core reached.
  grow(false);
  // Recount (dilation changed sizes), dissolve small islands and fill from neighbours.
  std::fill(sizes.begin(), sizes.end(), 0);
  for (int i = 0; i < n; ++i)
    if (label[i] >= 0) ++sizes[label[i]];
  dissolveSmall();
  dilate(false);
  // Points reachable but without normals can only be joined by dilation; the rest stay -1.

  // 5. Regions made of sticks meeting at an angle are cut into the sticks.
  splitStickRegions(scan, field, neighbours, options, &label);
  // 6. A level face is cut from what hangs below it.
  if (up) splitLevelFaces(scan, ranges, field, neighbours, options, *up, &label);
  int max_label = -1;
  for (int l : label) max_label = std::max(max_label, l);
  sizes.assign(static_cast<std::size_t>(max_label + 1), 0);

  // Renumber: by cluster, then by first point index.
  for (int i = 0; i < n; ++i)
    if (label[i] >= 0) ++sizes[label[i]];
  std::vector<int> first(sizes.size(), n);
  for (int i = n - 1; i >= 0; --i)
    if (label[i] >= 0) first[label[i]] = i;
  std::vector<int> order;
  for (std::size_t r = 0; r < sizes.size(); ++r)
    if (sizes[r] >= options.min_region_points) order.push_back(static_cast<int>(r));
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const int ca = cluster_of[first[a]], cb = cluster_of[first[b]];
    return ca != cb ? ca < cb : first[a] < first[b];
  });
  std::vector<int> renumber(sizes.size(), -1);
  for (std::size_t k = 0; k < order.size(); ++k) renumber[order[k]] = static_cast<int>(k);
  std::vector<Region> regions(order.size());
  for (int i = 0; i < n; ++i) {
    if (label[i] < 0) continue;
    label[i] = renumber[label[i]];
    if (label[i] >= 0) regions[label[i]].point_indices.push_back(i);
  }
  for (std::size_t k = 0; k < regions.size(); ++k) {
    Region& r = regions[k];
    r.id = static_cast<int>(k);
    r.cluster = cluster_of[r.point_indices.front()];
    Sum3 sum, nsum, core_nsum;
    double csum = 0, rsum = 0;
    int with_normal = 0, core = 0;
    for (int i : r.point_indices) {
      sum.add(scan.points[i].cast<double>());
      rsum += ranges[i];
      if (hasNormal(i)) {
        nsum.add(field.normals[i].cast<double>());
        csum += field.curvature[i];
        ++with_normal;
        if (!flags[i]) core_nsum.add(field.normals[i].cast<double>()), ++core;
      }
      if (flags[i] & kJumpEdge) ++r.jump_edge_points;
      if (flags[i] & kCreaseEdge) ++r.crease_edge_points;
    }
    const double cnt = static_cast<double>(r.point_indices.size());
    r.centroid = sum.value() / cnt;
    r.mean_range = rsum / cnt;
    if (with_normal > 0) {
      // Edge points' normals blend both sides of a crease: average the core when any.
      r.mean_normal = core > 0 ? core_nsum.value().normalized() : nsum.value().normalized();
      r.mean_curvature = csum / with_normal;
    }
  }
  return regions;
}

}  // namespace fclass

#include "engine/lowlevel/object_isolation.h"

#include <algorithm>
#include <numeric>

#include "engine/core/scatter.h"
#include "engine/lowlevel/jump_edges.h"
#include "engine/lowlevel/support_plane.h"

namespace fclass {
namespace {

int findRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

/// Grid components of low (plane-level) points whose boundary is mostly above-plane
/// points that they continue into without a depth jump: the inside bottom of a
/// container. (The floor seen through a frame is bounded by jumps only and stays
/// ground.) They belong to the object around them; they are added to `keep` and
/// returned.
std::vector<int> recoverEnclosed(const Scan& scan, const std::vector<float>& ranges,
                                 const Neighbourhood& neighbours, const LowLevelOptions& options,
                                 std::vector<char>* keep_io) {
  std::vector<char>& keep = *keep_io;
  const int w = scan.width, h = scan.height, n = w * h;
  const auto& valid = neighbours.valid();
  // Only patches inside the bounding box of the above-plane points can be enclosed by
  // them; a patch reaching past the box is open ground.
  int bu0 = w, bu1 = -1, bv0 = h, bv1 = -1;
  for (int i = 0; i < n; ++i) {
    if (!keep[i]) continue;
    const int u = i % w, v = i / w;
    bu0 = std::min(bu0, u), bu1 = std::max(bu1, u), bv0 = std::min(bv0, v), bv1 = std::max(bv1, v);
  }
  std::vector<int> recovered;
  if (bu1 < 0) return recovered;
  const int bw = bu1 - bu0 + 1;
  auto local = [&](int i) { return (i / w - bv0) * bw + (i % w - bu0); };
  std::vector<char> seen(static_cast<std::size_t>(bw) * (bv1 - bv0 + 1), 0);
  std::vector<int> members;
  for (int sv = bv0; sv <= bv1; ++sv) {
    for (int su = bu0; su <= bu1; ++su) {
      const int s = sv * w + su;
      if (!valid[s] || keep[s] || seen[local(s)]) continue;
      members.clear();
      members.push_back(s);
      seen[local(s)] = 1;
      long above = 0, other = 0, above_continuous = 0;
      bool open = false;
      for (std::size_t head = 0; head < members.size(); ++head) {
        const int i = members[head];
        const int u = i % w, v = i / w;
        const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
        for (int k = 0; k < 4; ++k) {
          const int uu = u + du[k], vv = v + dv[k];
          if (uu < 0 || vv < 0 || uu >= w || vv >= h) {
            ++other;
            continue;
          }
          const int j = vv * w + uu;
          if (keep[j]) {
            ++above;
            above_continuous += !isDepthJump(options, ranges[i], ranges[j]);
          } else if (!valid[j] || isDepthJump(options, ranges[i], ranges[j])) {
            ++other;
          } else if (uu < bu0 || uu > bu1 || vv < bv0 || vv > bv1) {
            open = true;  // continues outside the box: open ground
          } else if (!seen[local(j)]) {
            seen[local(j)] = 1;
            members.push_back(j);
          }
        }
      }
      if (!open && above > 0 &&
          above >= options.enclosed_ground_fraction * static_cast<double>(above + other) &&
          above_continuous >= options.enclosed_continuous_fraction * static_cast<double>(above))
        recovered.insert(recovered.end(), members.begin(), members.end());
    }
  }
  for (int i : recovered) keep[i] = 1;
  std::sort(recovered.begin(), recovered.end());
  return recovered;
}

}  // namespace

Isolation isolateObjects(const Scan& scan, const std::vector<float>& ranges,
                         const SupportPlane& ground, const Neighbourhood& neighbours,
                         const LowLevelOptions& options) {
  const int n = static_cast<int>(scan.points.size());
  std::vector<char> keep(n, 0);
  for (int i = 0; i < n; ++i) {
    if (Scan::isHole(scan.points[i])) continue;
    if (!ground.found) {
      keep[i] = 1;
      continue;
    }
    const double h = ground.height(scan.points[i].cast<double>());
    keep[i] = h > planeBand(options, ranges[i]) + options.min_height_above_plane;
  }
  Isolation out;
  if (ground.found && neighbours.organized())
    out.recovered = recoverEnclosed(scan, ranges, neighbours, options, &keep);
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  const double min_gap = neighbours.organized() ? 0.0 : 2.5 * neighbours.medianSpacing();
  for (int i = 0; i < n; ++i) {
    if (!keep[i]) continue;
    const double tol =
        std::max(min_gap, depthThreshold(options.cluster_tolerance_base,
                                         options.cluster_tolerance_factor, ranges[i]));
    neighbours.forEachForward(i, options.cluster_window, [&](int j, int steps) {
      if (!keep[j]) return;
      if ((scan.points[i] - scan.points[j]).norm() > tol * steps) return;
      const int a = findRoot(parent, i), b = findRoot(parent, j);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    });
  }
  // Components in order of their first point; then by size.
  std::vector<int> component(n, -1);
  std::vector<std::vector<int>> members;
  for (int i = 0; i < n; ++i) {
    if (!keep[i]) continue;
    const int r = findRoot(parent, i);
    if (component[r] < 0) {
      component[r] = static_cast<int>(members.size());
      members.emplace_back();
    }
    members[component[r]].push_back(i);
  }
  std::vector<int> order(members.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return members[a].size() > members[b].size(); });

  out.cluster_of.assign(n, -1);
  for (int c : order) {
    if (static_cast<int>(members[c].size()) < options.min_cluster_points) break;
    Cluster cl;
    cl.point_indices = std::move(members[c]);
    Sum3 sum;
    double top = -1e300;
    for (int i : cl.point_indices) {
      sum.add(scan.points[i].cast<double>());
      top = std::max(top, ground.height(scan.points[i].cast<double>()));
      out.cluster_of[i] = static_cast<int>(out.clusters.size());
    }
    cl.centroid = sum.value() / static_cast<double>(cl.point_indices.size());
    cl.max_height = top;
    out.clusters.push_back(std::move(cl));
  }
  return out;
}

}  // namespace fclass

#include "engine/lowlevel/object_isolation.h"

#include <algorithm>
#include <iterator>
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

/// Connected components of the `keep` points: neighbours (grid window of radius
/// cluster_window, or the k-NN graph) closer than depthThreshold(cluster_tolerance_*) ·
/// steps in 3D (k-NN graphs: at least 2.5x the median point spacing). Largest first
/// (ties: the one whose first point comes first), each ascending.
std::vector<std::vector<int>> components(const Scan& scan, const std::vector<float>& ranges,
                                         const Neighbourhood& neighbours,
                                         const LowLevelOptions& options,
                                         const std::vector<char>& keep) {
  const int n = static_cast<int>(scan.points.size());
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
  std::stable_sort(
      members.begin(), members.end(),
      [](const std::vector<int>& a, const std::vector<int>& b) { return a.size() > b.size(); });
  return members;
}

/// An object lower than this many band heights loses a third or more of its height to
/// the band (lowObject).
constexpr double kLowObjectBands = 3.0;
/// Smallest incidence cosine of a ray on the plane (a ray grazing it within 3 deg).
constexpr double kMinIncidence = 0.05;
/// Fewest floor samples for a measured noise scale (fewer: the model's, 1).
constexpr std::size_t kMinFloorSamples = 30;
/// The floor around the object: its pixel box widened by this fraction of its size on
/// each side (and at least kFloorMarginPx pixels).
constexpr double kFloorMargin = 0.25;
constexpr int kFloorMarginPx = 10;

/// One deviation of a floor point's height at `p` (sensor frame, m) by the depth noise
/// model: the range error lies along the ray, so it moves the point off the plane by
/// the incidence cosine of the ray times sigma(range).
double heightSigma(const Scan& scan, const SupportPlane& ground, const DepthNoise& noise,
                   const Eigen::Vector3d& p) {
  const Eigen::Vector3d ray = p - scan.sensor_origin.cast<double>();
  const double r = ray.norm();
  if (!(r > 0)) return noise.sigma(0);
  return noise.sigma(r) * std::max(kMinIncidence, std::abs(ground.normal.dot(ray)) / r);
}

/// The floor's height scatter next to the points `object` (scan indices) as a multiple
/// of heightSigma: 1.4826 times the median absolute deviation of h / heightSigma over the
/// plane-band points (not `keep`) round the object's pixel box, in the frame it makes
/// widened by kFloorMargin.
/// This is what the sensor, the plane's fit and the floor's own unevenness leave there;
/// 1 (the model) with fewer than kMinFloorSamples samples.
double floorNoiseScale(const Scan& scan, const std::vector<float>& ranges,
                       const SupportPlane& ground, const Neighbourhood& neighbours,
                       const LowLevelOptions& options, const std::vector<char>& keep,
                       const std::vector<int>& object) {
  const int w = scan.width, h = scan.height;
  int u0 = w, u1 = -1, v0 = h, v1 = -1;
  for (int i : object) {
    u0 = std::min(u0, i % w), u1 = std::max(u1, i % w);
    v0 = std::min(v0, i / w), v1 = std::max(v1, i / w);
  }
  if (u1 < 0) return 1.0;
  const int mu = std::max(kFloorMarginPx, static_cast<int>(kFloorMargin * (u1 - u0 + 1)));
  const int mv = std::max(kFloorMarginPx, static_cast<int>(kFloorMargin * (v1 - v0 + 1)));
  const int a0 = std::max(0, u0 - mu), a1 = std::min(w - 1, u1 + mu);
  const int b0 = std::max(0, v0 - mv), b1 = std::min(h - 1, v1 + mv);
  const auto& valid = neighbours.valid();
  std::vector<double> z;
  for (int v = b0; v <= b1; ++v)
    for (int u = a0; u <= a1; ++u) {
      const int i = v * w + u;
      // Inside the object's own box lies what the band took of it (a plate's well).
      if (u >= u0 && u <= u1 && v >= v0 && v <= v1) continue;
      if (!valid[i] || keep[i]) continue;
      const Eigen::Vector3d p = scan.points[i].cast<double>();
      const double height = ground.height(p);
      if (std::abs(height) > planeBand(options, ranges[i])) continue;
      z.push_back(height / heightSigma(scan, ground, options.attached_noise, p));
    }
  if (z.size() < kMinFloorSamples) return 1.0;
  auto median = [](std::vector<double>* x) {
    const auto mid = x->begin() + static_cast<std::ptrdiff_t>(x->size() / 2);
    std::nth_element(x->begin(), mid, x->end());
    return *mid;
  };
  const double m = median(&z);
  for (double& x : z) x = std::abs(x - m);
  return 1.4826 * median(&z);
}

/// True when the band removed with the plane takes a large share of the object's height:
/// its top (the highest of `object`) stands less than kLowObjectBands times the band's
/// height at its range above the plane. A dish, a bent wire or a rolled-up canopy lying
/// on the floor loses its rim, its bends or its lower half to the band; a seat on legs
/// or a cup stands clear of it, its band-deep foot a sliver of its height.
bool lowObject(const Scan& scan, const std::vector<float>& ranges, const SupportPlane& ground,
               const LowLevelOptions& options, const std::vector<int>& object) {
  double top = -1e300;
  int at = object.front();
  for (int i : object) {
    const double h = ground.height(scan.points[i].cast<double>());
    if (h > top) top = h, at = i;
  }
  const double band = planeBand(options, ranges[at]) + options.min_height_above_plane;
  return top < kLowObjectBands * band;
}

/// Band points that continue the kept points out of the band: breadth first from every
/// kept point through 4-neighbours without a depth jump, those higher above `ground`
/// than options.attached_min_sigmas · `scale` · heightSigma. They are added to `keep`
/// and returned, ascending.
std::vector<int> recoverAttached(const Scan& scan, const std::vector<float>& ranges,
                                 const SupportPlane& ground, const Neighbourhood& neighbours,
                                 const LowLevelOptions& options, double scale,
                                 std::vector<char>* keep_io) {
  std::vector<char>& keep = *keep_io;
  const int w = scan.width, h = scan.height, n = w * h;
  const auto& valid = neighbours.valid();
  std::vector<int> queue, attached;
  for (int i = 0; i < n; ++i)
    if (keep[i]) queue.push_back(i);
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int i = queue[head];
    forEachSideNeighbour(i, w, h, [&](int j) {
      if (keep[j] || !valid[j] || isDepthJump(options, ranges[i], ranges[j])) return;
      const Eigen::Vector3d p = scan.points[j].cast<double>();
      const double least = options.attached_min_sigmas * scale *
                           heightSigma(scan, ground, options.attached_noise, p);
      if (ground.height(p) <= least) return;
      keep[j] = 1;
      attached.push_back(j);
      queue.push_back(j);
    });
  }
  std::sort(attached.begin(), attached.end());
  return attached;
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
  std::vector<std::vector<int>> members = components(scan, ranges, neighbours, options, keep);
  if (ground.found && neighbours.organized() && options.attached_min_sigmas > 0 &&
      !members.empty() && static_cast<int>(members.front().size()) >= options.min_cluster_points &&
      lowObject(scan, ranges, ground, options, members.front())) {
    // What continues the object into the band, read against the floor's noise beside it.
    const double scale =
        floorNoiseScale(scan, ranges, ground, neighbours, options, keep, members.front());
    out.attached = recoverAttached(scan, ranges, ground, neighbours, options, scale, &keep);
    if (!out.attached.empty()) {
      std::vector<int> all;
      std::set_union(out.recovered.begin(), out.recovered.end(), out.attached.begin(),
                     out.attached.end(), std::back_inserter(all));
      out.recovered = std::move(all);
      members = components(scan, ranges, neighbours, options, keep);
    }
  }
  out.cluster_of.assign(n, -1);
  for (std::vector<int>& m : members) {
    if (static_cast<int>(m.size()) < options.min_cluster_points) break;
    Cluster cl;
    cl.point_indices = std::move(m);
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

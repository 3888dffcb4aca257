#include "engine/lowlevel/cluster_refinement.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <iterator>
#include <map>
#include <numeric>
#include <utility>

#include "engine/core/disjoint_sets.h"
#include "engine/lowlevel/jump_edges.h"
#include "engine/lowlevel/neighbourhood.h"
#include "engine/lowlevel/pixel_hull.h"
#include "engine/lowlevel/point_spread.h"

namespace fclass {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// What the grid says about two adjacent regions of one cluster.
struct PairBoundary {
  int links = 0;  ///< depth-continuous 4-neighbour links between them
};

/// Depth-continuous 4-neighbour links between different regions of the same cluster.
std::map<std::pair<int, int>, PairBoundary> regionBoundaries(const Scan& scan,
                                                             const std::vector<float>& ranges,
                                                             const LowLevelOptions& options,
                                                             const LowLevelResult& res) {
  std::map<std::pair<int, int>, PairBoundary> out;
  const int w = scan.width, h = scan.height;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const int i = v * w + u;
      const int ra = res.region_of[i];
      if (ra < 0) continue;
      for (int dir = 0; dir < 2; ++dir) {  // right, down
        const int du = dir == 0 ? 1 : 0, dv = dir == 0 ? 0 : 1;
        if (u + du >= w || v + dv >= h) continue;
        const int j = i + dv * w + du;
        const int rb = res.region_of[j];
        if (rb < 0 || rb == ra || res.cluster_of[i] != res.cluster_of[j]) continue;
        if (isDepthJump(options, ranges[i], ranges[j])) continue;
        ++out[{std::min(ra, rb), std::max(ra, rb)}].links;
      }
    }
  return out;
}

/// True when regions a and b meet in a concave fold of at least `min_fold_deg`.
bool concaveFold(const Region& a, const Region& b, double min_fold_deg) {
  const double cos_fold = a.mean_normal.dot(b.mean_normal);
  if (cos_fold > std::cos(min_fold_deg * kPi / 180)) return false;
  return (a.mean_normal - b.mean_normal).dot(a.centroid - b.centroid) < 0;
}

/// Extent of a piece: its thinnest principal extent and its lowest point.
struct PieceShape {
  double thinnest = 0;  ///< m, smallest extent along the points' principal axes
  double lowest = 0;    ///< m, lowest point above what was removed with the plane
  double highest = 0;   ///< m, highest point, same reference
  double fill = 0;      ///< pixels / area of their convex hull in the image (px²)
};

/// Pixels of any cluster (cluster_of ≥ 0) whose centres lie inside `hull`.
long pixelsInside(const std::vector<Pixel>& hull, int width, const std::vector<int>& cluster_of) {
  if (hull.size() < 3) return 0;
  long u0 = hull[0].first, u1 = u0, v0 = hull[0].second, v1 = v0;
  for (const Pixel& p : hull) {
    u0 = std::min(u0, p.first), u1 = std::max(u1, p.first);
    v0 = std::min(v0, p.second), v1 = std::max(v1, p.second);
  }
  long n = 0;
  for (long v = v0; v < v1; ++v)
    for (long u = u0; u < u1; ++u) {
      if (cluster_of[static_cast<size_t>(v * width + u)] < 0) continue;
      // Centre (u + ½, v + ½), doubled to stay in integers, against every edge.
      const Pixel c{2 * u + 1, 2 * v + 1};
      bool inside = true;
      for (size_t i = 0; i < hull.size() && inside; ++i) {
        const Pixel a{2 * hull[i].first, 2 * hull[i].second};
        const Pixel b{2 * hull[(i + 1) % hull.size()].first,
                      2 * hull[(i + 1) % hull.size()].second};
        inside = turn(a, b, c) >= 0;
      }
      n += inside ? 1 : 0;
    }
  return n;
}

/// Cells (seam_footprint_cell m squares) of the support plane under the points of idx.
std::vector<std::pair<long, long>> footprintCells(const Scan& scan, const SupportPlane& ground,
                                                  const std::vector<int>& idx, double cell) {
  const Eigen::Vector3d n = ground.normal.normalized();
  const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
  std::vector<std::pair<long, long>> cells;
  cells.reserve(idx.size());
  for (int i : idx) {
    const Eigen::Vector3d p = scan.points[i].cast<double>();
    cells.push_back(
        {std::lround(std::floor(e1.dot(p) / cell)), std::lround(std::floor(e2.dot(p) / cell))});
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return cells;
}

/// |a ∩ b| / min(|a|, |b|) of two sorted cell sets.
double footprintOverlap(const std::vector<std::pair<long, long>>& a,
                        const std::vector<std::pair<long, long>>& b) {
  if (a.empty() || b.empty()) return 0;
  std::vector<std::pair<long, long>> common;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
  return static_cast<double>(common.size()) / static_cast<double>(std::min(a.size(), b.size()));
}

/// The shape of a piece; its outline fill counts every object pixel inside the piece's
/// hull (the piece it touches and other objects in front of it fill it too).
PieceShape pieceShape(const Scan& scan, const SupportPlane& ground, const std::vector<int>& idx,
                      const std::vector<int>& cluster_of) {
  PieceShape out;
  if (idx.size() < 3) return out;
  const PointSpread spread = pointSpread(scan, idx);
  out.thinnest = 1e300;
  out.lowest = 1e300;
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d a = spread.axes.col(axis);
    double lo = 1e300, hi = -1e300;
    for (int i : idx) {
      const double t = a.dot(scan.points[i].cast<double>() - spread.mean);
      lo = std::min(lo, t);
      hi = std::max(hi, t);
    }
    out.thinnest = std::min(out.thinnest, hi - lo);
  }
  out.highest = -1e300;
  for (int i : idx) {
    const Eigen::Vector3d p = scan.points[i].cast<double>();
    const double h = ground.height(p) - ground.removedHeight(p.norm());
    out.lowest = std::min(out.lowest, h);
    out.highest = std::max(out.highest, h);
  }
  const std::vector<Pixel> hull = pixelHull(scan.width, idx);
  const double area = hullArea(hull);
  out.fill = area > 0 ? static_cast<double>(pixelsInside(hull, scan.width, cluster_of)) / area : 0;
  return out;
}

/// Cuts clusters at seams between touching objects; returns {seams, new clusters}. Writes new
/// cluster ids into res->cluster_of and the regions (ids above the existing ones).
std::pair<int, int> splitAtSeams(const Scan& scan, const std::vector<float>& ranges,
                                 const LowLevelOptions& options, LowLevelResult* res) {
  if (!scan.organized() || !options.seam_cutting) return {0, 0};
  const auto boundaries = regionBoundaries(scan, ranges, options, *res);
  const int nr = static_cast<int>(res->regions.size());
  // Region adjacency without the seams, per cluster.
  std::vector<std::vector<std::pair<int, int>>> joined(nr);  // (other region, links)
  int seams = 0;
  for (const auto& [pair, b] : boundaries) {
    if (b.links < options.seam_min_links) continue;
    const Region& ra = res->regions[pair.first];
    const Region& rb = res->regions[pair.second];
    const bool seam = concaveFold(ra, rb, options.seam_min_fold_deg);
    if (seam) {
      ++seams;
      continue;
    }
    joined[pair.first].push_back({pair.second, b.links});
    joined[pair.second].push_back({pair.first, b.links});
  }
  if (seams == 0) return {0, 0};

  // Components of regions (breadth-first, in region order: deterministic).
  std::vector<int> component(nr, -1);
  std::vector<int> component_points;
  std::vector<int> component_cluster;
  for (int r = 0; r < nr; ++r) {
    if (component[r] >= 0) continue;
    const int c = static_cast<int>(component_points.size());
    component_points.push_back(0);
    component_cluster.push_back(res->regions[r].cluster);
    std::deque<int> todo{r};
    component[r] = c;
    while (!todo.empty()) {
      const int q = todo.front();
      todo.pop_front();
      component_points[c] += static_cast<int>(res->regions[q].point_indices.size());
      for (const auto& [o, links] : joined[q])
        if (component[o] < 0) {
          component[o] = c;
          todo.push_back(o);
        }
    }
  }
  // Small components join the neighbour (same cluster) they share most links with.
  const int nc = static_cast<int>(component_points.size());
  std::vector<int> target(nc);
  std::iota(target.begin(), target.end(), 0);
  auto big = [&](int c) { return component_points[c] >= options.min_cluster_points; };
  std::vector<std::map<int, int>> links_to(nc);  // small component -> (big one, links)
  for (const auto& [pair, b] : boundaries) {
    const int ca = component[pair.first], cb = component[pair.second];
    if (ca == cb) continue;
    if (!big(ca) && big(cb)) links_to[ca][cb] += b.links;
    if (!big(cb) && big(ca)) links_to[cb][ca] += b.links;
  }
  for (int c = 0; c < nc; ++c) {
    int best = -1, best_links = 0;
    for (const auto& [o, l] : links_to[c])
      if (l > best_links) best = o, best_links = l;
    if (best >= 0) target[c] = best;
  }
  // Per old cluster: the largest component keeps the id, the other big ones get new ids.
  std::map<int, std::vector<int>> big_of_cluster;
  for (int c = 0; c < nc; ++c)
    if (target[c] == c && big(c)) big_of_cluster[component_cluster[c]].push_back(c);
  // A cut stands only when every piece looks like a whole object of its own: a solid (no
  // thin plate, no stick: a seat, a back, legs, a handle stay with their object) with a
  // convex outline in the image (a frame of slats is not one), reaching down to the
  // support or at least into the lower half of its height (the rest hidden behind the
  // other piece; not a lid on top of it); and one piece is seen standing on the support.
  std::vector<std::vector<int>> comp_points(nc);
  for (int r = 0; r < nr; ++r) {
    const int c = target[component[r]];
    auto& pts = comp_points[c];
    pts.insert(pts.end(), res->regions[r].point_indices.begin(),
               res->regions[r].point_indices.end());
  }
  for (auto it = big_of_cluster.begin(); it != big_of_cluster.end();) {
    bool all_solid = it->second.size() >= 2, grounded = false;
    for (int c : it->second) {
      const PieceShape shape = pieceShape(scan, res->ground, comp_points[c], res->cluster_of);
      all_solid =
          all_solid && shape.thinnest >= options.seam_min_solid_extent &&
          shape.fill >= options.seam_min_outline_fill &&
          (shape.lowest <= options.seam_max_ground_gap || shape.lowest <= 0.5 * shape.highest);
      grounded = grounded || shape.lowest <= options.seam_max_ground_gap;
    }
    // Side by side, not one under the other (a cabinet under the top resting on it).
    std::vector<std::vector<std::pair<long, long>>> footprints;
    if (all_solid && grounded)
      for (int c : it->second)
        footprints.push_back(
            footprintCells(scan, res->ground, comp_points[c], options.seam_footprint_cell));
    for (size_t x = 0; x < footprints.size() && all_solid; ++x)
      for (size_t y = x + 1; y < footprints.size() && all_solid; ++y)
        all_solid =
            footprintOverlap(footprints[x], footprints[y]) <= options.seam_max_footprint_overlap;
    if (all_solid && grounded)
      ++it;
    else
      it = big_of_cluster.erase(it);
  }
  std::vector<int> new_cluster(nc, -1);
  int next_id = static_cast<int>(res->clusters.size());
  int added = 0;
  for (auto& [cluster, comps] : big_of_cluster) {
    std::stable_sort(comps.begin(), comps.end(),
                     [&](int a, int b) { return component_points[a] > component_points[b]; });
    for (size_t k = 0; k < comps.size(); ++k) new_cluster[comps[k]] = k == 0 ? cluster : next_id++;
    added += static_cast<int>(comps.size()) - 1;
  }
  if (added == 0) return {seams, 0};
  std::vector<int> region_cluster(nr);
  for (int r = 0; r < nr; ++r) {
    const int c = target[component[r]];
    region_cluster[r] = new_cluster[c] >= 0 ? new_cluster[c] : res->regions[r].cluster;
  }
  // Points: those in regions take their region's cluster; the others (tiny regions,
  // holes in the region map) the nearest region's, walking the grid inside their cluster.
  const int w = scan.width, h = scan.height;
  const std::vector<int> old_cluster = res->cluster_of;
  std::vector<int> assigned(scan.points.size(), -1);
  std::deque<int> todo;
  for (std::size_t i = 0; i < scan.points.size(); ++i)
    if (res->region_of[i] >= 0 && old_cluster[i] >= 0) {
      assigned[i] = region_cluster[res->region_of[i]];
      todo.push_back(static_cast<int>(i));
    }
  while (!todo.empty()) {
    const int i = todo.front();
    todo.pop_front();
    forEachSideNeighbour(i, w, h, [&](int j) {
      if (assigned[j] >= 0 || old_cluster[j] != old_cluster[i]) return;
      assigned[j] = assigned[i];
      todo.push_back(j);
    });
  }
  for (std::size_t i = 0; i < scan.points.size(); ++i)
    if (old_cluster[i] >= 0 && assigned[i] >= 0) res->cluster_of[i] = assigned[i];
  for (int r = 0; r < nr; ++r) res->regions[r].cluster = region_cluster[r];
  res->clusters.resize(static_cast<std::size_t>(next_id));
  return {seams, added};
}

/// Joins clusters across occluders; returns the number of joined pairs. Rewrites
/// cluster ids in res->cluster_of and the regions to the union's lowest id.
int bridgeOccluders(const Scan& scan, const std::vector<float>& ranges,
                    const LowLevelOptions& options, LowLevelResult* res) {
  if (!scan.organized() || options.bridge_min_lines <= 0) return 0;
  const int w = scan.width, h = scan.height;
  const int tangent = options.bridge_tangent_px;
  const double cos_bend = std::cos(options.bridge_max_bend_deg * kPi / 180);
  const std::vector<int>& cl = res->cluster_of;
  std::map<std::pair<int, int>, int> lines;
  // Direction of the surface at a run's end: from `tangent` px inside to the end point.
  auto sideDirection = [&](int end, int step, Eigen::Vector3d* d) {
    const int inner = end - step * tangent;
    for (int k = 1; k <= tangent; ++k) {
      const int q = end - step * k;
      if (q < 0 || q >= static_cast<int>(cl.size()) || cl[q] != cl[end]) return false;
      if (std::abs(step) == 1 && q / w != end / w) return false;  // off the row
    }
    *d = (scan.points[end] - scan.points[inner]).cast<double>();
    return d->norm() > 0;
  };
  auto walk = [&](int first, int count, int step) {
    int last = -1;       // last surface point on this line
    int gap = 0;         // pixels since `last` that are no surface: holes, occluders
    float gap_far = -1;  // m, farthest valid pixel of the gap (-1: only holes)
    for (int k = 0; k < count; ++k) {
      const int i = first + k * step;
      const bool hole = Scan::isHole(scan.points[i]);
      // A valid pixel that is no cluster point, or a point of another cluster in front
      // of the surface, is in the gap; it must turn out to be in front of both ends.
      const bool in_front = last >= 0 && !hole && cl[i] != cl[last] && ranges[i] < ranges[last] &&
                            isDepthJump(options, ranges[i], ranges[last]);
      if (hole || cl[i] < 0 || in_front) {
        if (last >= 0) {
          ++gap;
          if (!hole) gap_far = std::max(gap_far, ranges[i]);
        }
        continue;
      }
      if (last >= 0 && cl[i] != cl[last] && gap > 0) {
        const float nearest_end = std::min(ranges[last], ranges[i]);
        const bool occluded =
            gap_far < 0 || (gap_far < nearest_end && isDepthJump(options, gap_far, nearest_end));
        const Eigen::Vector3d a = scan.points[last].cast<double>();
        const Eigen::Vector3d b = scan.points[i].cast<double>();
        const Eigen::Vector3d across = b - a;
        Eigen::Vector3d da, db;
        if (occluded && across.norm() <= options.bridge_max_gap && sideDirection(last, step, &da) &&
            sideDirection(i, -step, &db) && da.normalized().dot(across.normalized()) >= cos_bend &&
            (-db).normalized().dot(across.normalized()) >= cos_bend)
          ++lines[{std::min(cl[last], cl[i]), std::max(cl[last], cl[i])}];
      }
      last = i;
      gap = 0;
      gap_far = -1;
    }
  };
  for (int v = 0; v < h; ++v) walk(v * w, w, 1);
  for (int u = 0; u < w; ++u) walk(u, h, w);

  DisjointSets sets(res->clusters.size());
  int joined = 0;
  for (const auto& [pair, n] : lines) {
    if (n < options.bridge_min_lines) continue;
    const int a = sets.find(pair.first), b = sets.find(pair.second);
    if (a == b) continue;
    sets.unite(std::max(a, b), std::min(a, b));  // the smaller id stays the root
    ++joined;
  }
  if (joined == 0) return 0;
  for (int& c : res->cluster_of)
    if (c >= 0) c = sets.find(c);
  for (Region& r : res->regions) r.cluster = sets.find(r.cluster);
  return joined;
}

/// Rebuilds res->clusters from res->cluster_of: ids made dense, largest first (ties:
/// lowest first index), centroids and heights recomputed.
void rebuildClusters(const Scan& scan, LowLevelResult* res) {
  const int old_count = static_cast<int>(res->clusters.size());
  std::vector<Cluster> built(old_count);
  for (std::size_t i = 0; i < res->cluster_of.size(); ++i)
    if (res->cluster_of[i] >= 0)
      built[res->cluster_of[i]].point_indices.push_back(static_cast<int>(i));
  std::vector<int> order;
  for (int c = 0; c < old_count; ++c)
    if (!built[c].point_indices.empty()) order.push_back(c);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    if (built[a].point_indices.size() != built[b].point_indices.size())
      return built[a].point_indices.size() > built[b].point_indices.size();
    return built[a].point_indices.front() < built[b].point_indices.front();
  });
  std::vector<int> rank(old_count, -1);
  std::vector<Cluster> clusters;
  for (int c : order) {
    rank[c] = static_cast<int>(clusters.size());
    Cluster k = std::move(built[c]);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    k.max_height = -1e300;
    for (int i : k.point_indices) {
      const Eigen::Vector3d p = scan.points[i].cast<double>();
      sum += p;
      k.max_height = std::max(k.max_height, res->ground.height(p));
    }
    k.centroid = sum / static_cast<double>(k.point_indices.size());
    clusters.push_back(std::move(k));
  }
  for (int& c : res->cluster_of)
    if (c >= 0) c = rank[c];
  for (Region& r : res->regions)
    if (r.cluster >= 0) r.cluster = rank[r.cluster];
  res->clusters = std::move(clusters);
  res->object_indices = res->clusters.front().point_indices;
}

}  // namespace

ClusterRefinement refineClusters(const Scan& scan, const std::vector<float>& ranges,
                                 const LowLevelOptions& options, LowLevelResult* res) {
  ClusterRefinement out;
  if (res->clusters.empty()) return out;
  const auto [seams, splits] = splitAtSeams(scan, ranges, options, res);
  out.seams = seams;
  out.splits = splits;
  out.bridges = bridgeOccluders(scan, ranges, options, res);
  if (out.splits > 0 || out.bridges > 0) rebuildClusters(scan, res);
  return out;
}

}  // namespace fclass

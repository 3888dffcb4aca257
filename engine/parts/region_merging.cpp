#include "engine/parts/region_merging.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <string>

#include "engine/core/scatter.h"
#include "engine/parts/part_fitting.h"
#include "engine/parts/part_relations.h"
#include "engine/parts/quadric_fit.h"
#include "engine/parts/strided_sample.h"

namespace fclass {

bool MergeOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(rms_growth >= 1))
    return fail("merge.rms_growth = " + std::to_string(rms_growth) + " must be >= 1");
  if (!(noise_rms >= 0))
    return fail("merge.noise_rms = " + std::to_string(noise_rms) + " must be >= 0");
  if (cylinder_starts < 1 || cylinder_starts > 4)
    return fail("merge.cylinder_starts = " + std::to_string(cylinder_starts) +
                " must be in [1, 4]");
  if (max_fit_points < 20)
    return fail("merge.max_fit_points = " + std::to_string(max_fit_points) + " must be >= 20");
  if (!(two_sided_fraction > 0 && two_sided_fraction < 0.5))
    return fail("merge.two_sided_fraction = " + std::to_string(two_sided_fraction) +
                " must be in (0, 0.5)");
  if (!(faces_length_ratio > 0 && faces_length_ratio <= 1))
    return fail("merge.faces_length_ratio = " + std::to_string(faces_length_ratio) +
                " must be in (0, 1]");
  if (!(tube_two_sided_junction_deg >= 0 && tube_two_sided_junction_deg <= tube_junction_deg))
    return fail(
        "merge.tube_two_sided_junction_deg = " + std::to_string(tube_two_sided_junction_deg) +
        " must be in [0, merge.tube_junction_deg]");
  if (!(tube_cut_spread >= 1))
    return fail("merge.tube_cut_spread = " + std::to_string(tube_cut_spread) + " must be >= 1");
  if (!(faces_length_growth >= 1))
    return fail("merge.faces_length_growth = " + std::to_string(faces_length_growth) +
                " must be >= 1");
  if (!(faces_angle_deg > 0 && faces_angle_deg < 90))
    return fail("merge.faces_angle_deg = " + std::to_string(faces_angle_deg) +
                " must be in (0, 90)");
  if (!(appendage_width_ratio > 1))
    return fail("merge.appendage_width_ratio = " + std::to_string(appendage_width_ratio) +
                " must be > 1");
  if (!(appendage_max_contact > 0))
    return fail("merge.appendage_max_contact = " + std::to_string(appendage_max_contact) +
                " must be > 0");
  if (!(appendage_min_fill >= 0))
    return fail("merge.appendage_min_fill = " + std::to_string(appendage_min_fill) +
                " must be >= 0");
  if (!(boundary_points_per_pixel > 0))
    return fail("merge.boundary_points_per_pixel = " + std::to_string(boundary_points_per_pixel) +
                " must be > 0");
  if (!(stick_corner_deg > 0 && stick_corner_deg < 90))
    return fail("merge.stick_corner_deg = " + std::to_string(stick_corner_deg) +
                " must be in (0, 90)");
  if (min_part_points < 1)
    return fail("merge.min_part_points = " + std::to_string(min_part_points) + " must be >= 1");
  if (!(level_angle_deg > 0 && level_angle_deg < 90))
    return fail("merge.level_angle_deg = " + std::to_string(level_angle_deg) +
                " must be in (0, 90)");
  if (!(level_fraction > 0 && level_fraction <= 1))
    return fail("merge.level_fraction = " + std::to_string(level_fraction) + " must be in (0, 1]");
  if (!(hanging_drop > 0))
    return fail("merge.hanging_drop = " + std::to_string(hanging_drop) + " must be > 0 m");
  return true;
}

namespace {

struct Surface {
  double rms = 0;
  QuadricFit fit;  // the best of plane / sphere / cylinder by rms
};

Surface fitSurface(const std::vector<Eigen::Vector3d>& points,
                   const std::vector<Eigen::Vector3d>& normals, const std::vector<int>& idx,
                   const MergeOptions& o) {
  Surface s;
  const std::vector<int> sub = stridedSample(idx, o.max_fit_points);
  if (sub.size() < 8) return s;
  std::vector<Eigen::Vector3d> pts, nrm;
  for (int i : sub) {
    pts.push_back(points[i]);
    if (!normals.empty()) nrm.push_back(normals[i]);
  }
  QuadricFitOptions qo;
  qo.max_fit_points = o.max_fit_points;
  qo.cylinder_starts = o.cylinder_starts;
  const QuadricFit fits[3] = {fitPlane(pts), fitSphere(pts, qo), fitCylinder(pts, nrm, qo)};
  s.rms = INFINITY;
  for (const QuadricFit& f : fits)
    if (f.type != QuadricType::kNone && f.residual_rms < s.rms) {
      s.rms = f.residual_rms;
      s.fit = f;
    }
  if (!std::isfinite(s.rms)) s.rms = 0;
  return s;
}

/// True when the group's normals face both away from and toward the fitted axis/centre.
bool twoSided(const Surface& s, const std::vector<Eigen::Vector3d>& points,
              const std::vector<Eigen::Vector3d>& normals, const std::vector<int>& idx,
              const MergeOptions& o) {
  if (normals.empty() ||
      (s.fit.type != QuadricType::kCylinder && s.fit.type != QuadricType::kSphere))
    return false;
  const std::vector<int> sub = stridedSample(idx, o.max_fit_points);
  int out = 0, in = 0, n = 0;
  for (int i : sub) {
    if (!normals[i].allFinite()) continue;
    Eigen::Vector3d radial = points[i] - s.fit.center;
    if (s.fit.type == QuadricType::kCylinder) radial -= radial.dot(s.fit.axis) * s.fit.axis;
    if (radial.norm() < 1e-9) continue;
    const double c = normals[i].dot(radial.normalized());
    ++n;
    if (c > 0.3) ++out;
    if (c < -0.3) ++in;
  }
  return n > 0 && out >= o.two_sided_fraction * n && in >= o.two_sided_fraction * n;
}

SurfaceShape shapeOf(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& idx) {
  const std::vector<int> sub = stridedSample(idx, 2000);
  SurfaceShape sh = measureShape(points, sub, Eigen::Vector3d::Zero());
  sh.area *= static_cast<double>(idx.size()) / std::max<size_t>(1, sub.size());
  sh.thickness = sh.area / std::max(sh.length, 1e-9);
  sh.elongation = sh.area > 0 ? sh.length * sh.length / sh.area : 1;
  return sh;
}

/// Direction in which a piece leaves the junction point `c`: from `c` to the centroid of
/// the piece's points within `r` of it (m, object frame). Zero when fewer than 5 points lie
/// that close or their centroid sits on `c` (the piece surrounds the junction). Unlike a
/// principal direction it stays along the piece when `r` is no larger than its width.
Eigen::Vector3d outgoingDirection(const std::vector<Eigen::Vector3d>& points,
                                  const std::vector<int>& idx, const Eigen::Vector3d& c, double r) {
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  int count = 0;
  for (int i : idx)
    if ((points[i] - c).norm() <= r) {
      m += points[i];
      ++count;
    }
  if (count < 5) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d d = m / count - c;
  if (d.norm() < 0.2 * r) return Eigen::Vector3d::Zero();
  return d.normalized();
}

/// RMS distance (m) of the points of `idx` within `r` of `c` from the line through `c`
/// along the unit direction `d`: how wide the piece is where it leaves `c`.
double lateralSpread(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& idx,
                     const Eigen::Vector3d& c, const Eigen::Vector3d& d, double r) {
  double sum = 0;
  int count = 0;
  for (int i : idx) {
    const Eigen::Vector3d v = points[i] - c;
    if (v.norm() > r) continue;
    sum += (v - v.dot(d) * d).squaredNorm();
    ++count;
  }
  return count > 0 ? std::sqrt(sum / count) : 0;
}

/// The indices of `a` and `b` together in ascending order: a linear merge when both are
/// already ascending (every group after its first merge), else a sort.
std::vector<int> sortedUnion(const std::vector<int>& a, const std::vector<int>& b) {
  std::vector<int> u;
  u.reserve(a.size() + b.size());
  if (std::is_sorted(a.begin(), a.end()) && std::is_sorted(b.begin(), b.end())) {
    std::merge(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(u));
  } else {
    u = a;
    u.insert(u.end(), b.begin(), b.end());
    std::sort(u.begin(), u.end());
  }
  return u;
}

/// Principal (longest) axis of the points of `idx` (unit, object frame).
Eigen::Vector3d principalAxis(const std::vector<Eigen::Vector3d>& points,
                              const std::vector<int>& idx) {
  const std::vector<int> sub = stridedSample(idx, 400);
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (int i : sub) m += points[i];
  m /= static_cast<double>(std::max<size_t>(1, sub.size()));
  Scatter3 scatter;
  for (int i : sub) scatter.add(points[i] - m);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(scatter.matrix());
  return es.eigenvectors().col(2);
}

}  // namespace

GroupLink linkBetween(const std::vector<int>& ga, const std::vector<int>& gb,
                      const std::vector<RegionLink>& links) {
  GroupLink g;
  const std::set<int> a(ga.begin(), ga.end()), b(gb.begin(), gb.end());
  bool connected = false, occluded = false;
  for (const RegionLink& l : links) {
    if (!((a.count(l.a) && b.count(l.b)) || (a.count(l.b) && b.count(l.a)))) continue;
    g.boundary_length += l.boundary_length;
    connected = connected || l.connection == Connection::kConnected;
    occluded = occluded || l.connection == Connection::kOccluded;
  }
  g.connection = connected  ? Connection::kConnected
                 : occluded ? Connection::kOccluded
                            : Connection::kDisconnected;
  return g;
}

std::vector<std::vector<int>> mergeRegions(const std::vector<Eigen::Vector3d>& points,
                                           const std::vector<Eigen::Vector3d>& normals,
                                           const std::vector<std::vector<int>>& regions,
                                           const std::vector<RegionLink>& links,
                                           const MergeOptions& o) {
  const int n = static_cast<int>(regions.size());
  // Union-find style groups: group id = representative region; members and points.
  std::vector<int> group_of(n);
  std::vector<std::vector<int>> members(n), pts(n);
  // Σ over a group's original regions of points × (the region's own fit rms)²: how
  // smooth its pieces are. A union is judged against this, not against the rms of
  // earlier unions, so that one loose merge cannot license the next.
  std::vector<double> own_sq(n, 0);
  for (int r = 0; r < n; ++r) {
    group_of[r] = r;
    members[r] = {r};
    pts[r] = regions[r];
    const double rms = fitSurface(points, normals, pts[r], o).rms;
    own_sq[r] = static_cast<double>(pts[r].size()) * rms * rms;
  }
  // Group adjacency through connected links: (g1, g2) -> boundary length.
  auto adjacency = [&]() {
    std::map<std::pair<int, int>, int> adj;
    for (const RegionLink& l : links) {
      if (l.connection != Connection::kConnected) continue;
      if (l.a < 0 || l.b < 0 || l.a >= n || l.b >= n) continue;
      const int ga = group_of[l.a], gb = group_of[l.b];
      if (ga < 0 || gb < 0 || ga == gb) continue;
      adj[{std::min(ga, gb), std::max(ga, gb)}] += l.boundary_length;
    }
    return adj;
  };
  std::vector<std::optional<SurfaceShape>> shape(n);
  std::vector<std::optional<Eigen::Vector3d>> axis(n);
  auto axisOfGroup = [&](int g) -> const Eigen::Vector3d& {
    if (!axis[g]) axis[g] = principalAxis(points, pts[g]);
    return *axis[g];
  };
  auto shapeOfGroup = [&](int g) -> const SurfaceShape& {
    if (!shape[g]) shape[g] = shapeOf(points, pts[g]);
    return *shape[g];
  };
  // Per group: the area its points cover over its principal rectangle's (cached until it
  // merges). A strided sample covers the surface its points do: its area is not scaled.
  std::vector<std::optional<double>> fill(n);
  auto fillOfGroup = [&](int g) {
    if (!fill[g]) {
      const std::vector<int> sub = stridedSample(pts[g], 2000);
      const PrincipalBox box = principalBox(points, sub);
      const double rect = box.extents(0) * box.extents(1);
      fill[g] = rect > 0 ? measureShape(points, sub, Eigen::Vector3d::Zero()).area / rect : 1.0;
    }
    return *fill[g];
  };
  // The union's shape, measured at most once per candidate (both tests below use it).
  auto unionShape = [&](const std::vector<int>& u,
                        std::optional<SurfaceShape>& slot) -> const SurfaceShape& {
    if (!slot) slot = shapeOf(points, u);
    return *slot;
  };
  // The angle (rad) between the directions in which pieces a and b leave their
  // straightest junction (0: one straight continuation), or infinity when no junction
  // is a cross-section of both. Junctions: points of a next to b, grouped by proximity
  // (a ring cut in two meets itself twice). `tmax`: the thicker piece's thickness (m).
  auto junctionAngle = [&](int ga, int gb, double tmax) -> double {
    const ClosestPair cp = closestPair(points, pts[ga], pts[gb], 300);
    const double reach = cp.distance + std::max(0.005, 0.5 * tmax);
    const std::vector<int> sa_idx = stridedSample(pts[ga], 400),
                           sb_idx = stridedSample(pts[gb], 400);
    // A point of a farther than `reach` from b's bounding box is farther from every
    // point of b, so it is skipped without the search.
    const IndexedPointBox sb_box(points, sb_idx);
    std::vector<Eigen::Vector3d> near;
    for (int i : sa_idx) {
      if (std::sqrt(sb_box.squaredGapTo(points[i])) > reach) continue;
      for (int j : sb_idx)
        if ((points[i] - points[j]).norm() <= reach) {
          near.push_back((points[i] + points[j]) / 2);
          break;
        }
    }
    const double r = std::max(tmax, 0.004);
    double angle = INFINITY;
    std::vector<char> done(near.size(), 0);
    for (size_t k = 0; k < near.size(); ++k) {
      if (done[k]) continue;
      std::vector<Eigen::Vector3d> cut;
      for (size_t m = k; m < near.size(); ++m)
        if (!done[m] && (near[m] - near[k]).norm() <= r) {
          done[m] = 1;
          cut.push_back(near[m]);
        }
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (const auto& q : cut) c += q;
      c /= static_cast<double>(cut.size());
      // A continuation leaves the junction in opposite directions on the two sides...
      const Eigen::Vector3d da = outgoingDirection(points, pts[ga], c, r);
      const Eigen::Vector3d db = outgoingDirection(points, pts[gb], c, r);
      if (da.isZero() || db.isZero()) continue;
      // ... and the junction is a cross-section of both: neither piece is much wider
      // there than the cut (a bar met in its middle by a post is).
      double cut_spread = 0;
      for (const auto& q : cut) cut_spread += (q - c).squaredNorm();
      cut_spread = std::sqrt(cut_spread / static_cast<double>(cut.size()));
      const double allowed_spread = o.tube_cut_spread * cut_spread + o.noise_rms;
      if (lateralSpread(points, pts[ga], c, da, r) > allowed_spread ||
          lateralSpread(points, pts[gb], c, db, r) > allowed_spread)
        continue;
      angle = std::min(angle, std::acos(std::clamp(-da.dot(db), -1.0, 1.0)));
    }
    return angle;
  };
  // Bent-stick continuation test; returns its cost (≥ 1, after every smooth merge) or -1.
  auto tubeCost = [&](int ga, int gb, const std::vector<int>& u, double max_junction_deg,
                      std::optional<SurfaceShape>& union_shape) -> double {
    if (pts[ga].size() < 8 || pts[gb].size() < 8) return -1;
    const SurfaceShape& sa = shapeOfGroup(ga);
    const SurfaceShape& sb = shapeOfGroup(gb);
    const double tmax = std::max(sa.thickness, sb.thickness);
    const double tmin = std::min(sa.thickness, sb.thickness);
    if (!(tmin > 0) || tmax > o.tube_thickness_ratio * tmin) return -1;
    const SurfaceShape& su = unionShape(u, union_shape);
    if (su.elongation < o.tube_elongation) return -1;
    if (su.thickness > o.tube_thickness_growth * tmax) {
      // Not one continuing piece; perhaps two faces of one stick split at its crease: as
      // long as each other, the union no longer than either and as thick as both.
      const double lmax = std::max(sa.length, sb.length), lmin = std::min(sa.length, sb.length);
      const bool side_by_side =
          lmin >= o.faces_length_ratio * lmax && su.length <= o.faces_length_growth * lmax &&
          directionAngle(axisOfGroup(ga), axisOfGroup(gb)) <= o.faces_angle_deg * M_PI / 180 &&
          su.thickness <= o.tube_thickness_growth * (sa.thickness + sb.thickness);
      return side_by_side ? 1.0 + 1e-6 + M_PI : -1;
    }
    const double angle = junctionAngle(ga, gb, tmax);
    if (!(angle <= max_junction_deg * M_PI / 180)) return -1;
    return 1.0 + 1e-6 + angle;
  };
  // Two sticks that meet at an angle (a leg under a seat's rim strip, flush with it) or
  // whose union is no stick (two legs side by side, their faces coplanar within the
  // noise) are one smooth surface but two parts: only the bent-stick tests may join them.
  auto twoSticks = [&](int ga, int gb, const std::vector<int>& u,
                       std::optional<SurfaceShape>& union_shape) {
    if (pts[ga].size() < 8 || pts[gb].size() < 8) return false;
    if (shapeOfGroup(ga).elongation < o.tube_elongation ||
        shapeOfGroup(gb).elongation < o.tube_elongation)
      return false;
    if (directionAngle(axisOfGroup(ga), axisOfGroup(gb)) > o.stick_corner_deg * M_PI / 180)
      return true;
    return unionShape(u, union_shape).elongation < o.tube_elongation;
  };
  // A stick standing out of a much wider surface (itself no stick), touching it with its ends
  // (appendage_width_ratio, appendage_max_contact): pixel lengths from point counts, the
  // stick's length being sqrt(elongation · points) pixels, the boundary's its
  // boundary_length over boundary_points_per_pixel.
  auto standsOut = [&](int ga, int gb, int boundary) {
    if (pts[ga].size() < 8 || pts[gb].size() < 8) return false;
    // The stick has the fewer points (it is thinner and no longer than what it stands
    // out of); its tests are the cheap ones and run first.
    const bool a_thin = pts[ga].size() <= pts[gb].size();
    const int thin = a_thin ? ga : gb, wide = a_thin ? gb : ga;
    const SurfaceShape& st = shapeOfGroup(thin);
    if (st.elongation < o.tube_elongation) return false;
    const double length_px = std::sqrt(st.elongation * static_cast<double>(pts[thin].size()));
    if (boundary >= o.appendage_max_contact * length_px * o.boundary_points_per_pixel) return false;
    const SurfaceShape& sw = shapeOfGroup(wide);
    return sw.elongation < o.tube_elongation &&
           sw.thickness >= o.appendage_width_ratio * st.thickness &&
           fillOfGroup(wide) >= o.appendage_min_fill;
  };
  // Cache of evaluated candidate unions: cost (< 0: rejected) and, when a test measured it, its
  // shape (kept as the merged group's shape). A union that fails the smooth test keeps its
  // bent-stick tests pending: their cost is always above 1, the most a smooth union costs, so they
  // run only when no smooth union is left to win, and never for a pair one of whose groups merges
  // first.
  struct Candidate {
    double cost = -1;
    bool tube_pending = false;
    double junction_deg = 0;  // the pending tests' junction limit (deg)
    std::optional<SurfaceShape> shape;
  };
  std::map<std::pair<int, int>, Candidate> cache;
  // Per group: the median height of its level points when it is a level face, else NaN;
  // and its lowest point. Cached per group until it merges.
  const double cos_level = std::cos(o.level_angle_deg * M_PI / 180);
  std::vector<std::optional<double>> level_height(static_cast<size_t>(n)), lowest_z(level_height);
  auto levelHeight = [&](int g) -> double {
    if (level_height[g]) return *level_height[g];
    std::vector<double> z;
    int with_normal = 0;
    for (int i : pts[g]) {
      if (normals.empty() || !std::isfinite(normals[i].z())) continue;
      ++with_normal;
      if (normals[i].z() >= cos_level) z.push_back(points[i].z());
    }
    if (with_normal == 0 || z.size() < o.level_fraction * with_normal) {
      level_height[g] = NAN;
    } else {
      std::nth_element(z.begin(), z.begin() + z.size() / 2, z.end());
      level_height[g] = z[z.size() / 2];
    }
    return *level_height[g];
  };
  auto lowestOf = [&](int g) -> double {
    if (!lowest_z[g]) {
      double lowest = INFINITY;
      for (int i : pts[g]) lowest = std::min(lowest, points[i].z());
      lowest_z[g] = lowest;
    }
    return *lowest_z[g];
  };
  auto hangsBelow = [&](int hanging, int face) {
    const double h = levelHeight(face);
    return std::isfinite(h) && lowestOf(hanging) < h - o.hanging_drop;
  };
  auto evaluate = [&](int ga, int gb, int boundary) -> Candidate& {
    auto it = cache.find({ga, gb});
    if (it != cache.end()) return it->second;
    if (hangsBelow(ga, gb) || hangsBelow(gb, ga)) return cache[{ga, gb}] = Candidate{};
    const std::vector<int> u = sortedUnion(pts[ga], pts[gb]);
    const Surface s = fitSurface(points, normals, u, o);
    Candidate c;
    const double own_rms = std::sqrt((own_sq[ga] + own_sq[gb]) / static_cast<double>(u.size()));
    const double allowed = std::max(o.noise_rms, o.rms_growth * own_rms);
    c.cost = s.rms / std::max(allowed, 1e-12);
    if (twoSided(s, points, normals, u, o)) {  // a wall's two sides, or a tube bent round
      c.tube_pending = true;
      c.junction_deg = o.tube_two_sided_junction_deg;
    } else if (s.rms > allowed || twoSticks(ga, gb, u, c.shape) || standsOut(ga, gb, boundary)) {
      c.tube_pending = true;
      c.junction_deg = o.tube_junction_deg;
    }
    return cache[{ga, gb}] = std::move(c);
  };
  auto runTubeTests = [&](int ga, int gb, Candidate& c) {
    if (!c.tube_pending) return;
    c.tube_pending = false;
    c.cost = tubeCost(ga, gb, sortedUnion(pts[ga], pts[gb]), c.junction_deg, c.shape);
  };
  for (;;) {
    const auto adj = adjacency();
    int best_a = -1, best_b = -1;
    double best_cost = INFINITY;
    std::optional<SurfaceShape> best_shape;
    // The cheapest decided union, in adjacency order; with the pending tests run first
    // when no smooth union (cost <= 1) is among the decided ones.
    auto pick = [&](bool run_pending) {
      best_a = best_b = -1;
      best_cost = INFINITY;
      for (const auto& [key, len] : adj) {
        Candidate& c = evaluate(key.first, key.second, len);
        if (run_pending) runTubeTests(key.first, key.second, c);
        if (!c.tube_pending && c.cost >= 0 && c.cost < best_cost) {
          best_cost = c.cost;
          best_a = key.first;
          best_b = key.second;
          best_shape = c.shape;
        }
      }
    };
    pick(false);
    if (!(best_cost <= 1)) pick(true);
    if (best_a < 0) break;
    // Merge b into a (a < b keeps the smallest region id as representative).
    for (int r : members[best_b]) group_of[r] = best_a;
    members[best_a].insert(members[best_a].end(), members[best_b].begin(), members[best_b].end());
    pts[best_a] = sortedUnion(pts[best_a], pts[best_b]);
    members[best_b].clear();
    pts[best_b].clear();
    own_sq[best_a] += own_sq[best_b];
    shape[best_a] = best_shape;  // measured on the same sorted points, or unknown
    axis[best_a].reset();
    fill[best_a].reset();
    level_height[best_a].reset();
    lowest_z[best_a].reset();
    for (auto it = cache.begin(); it != cache.end();) {
      const auto& k = it->first;
      if (k.first == best_a || k.second == best_a || k.first == best_b || k.second == best_b)
        it = cache.erase(it);
      else
        ++it;
    }
  }
  // Small groups join their connected neighbour with the longest boundary, smallest
  // first, so that a chain of small pieces ends up in a big one.
  for (;;) {
    int small = -1;
    for (int g = 0; g < n; ++g)
      if (!members[g].empty() && static_cast<int>(pts[g].size()) < o.min_part_points &&
          (small < 0 || pts[g].size() < pts[small].size()))
        small = g;
    if (small < 0) break;
    const auto adj = adjacency();
    int target = -1, best_len = -1;
    for (const auto& [key, len] : adj) {
      int other = key.first == small ? key.second : key.second == small ? key.first : -1;
      if (other < 0) continue;
      if (len > best_len || (len == best_len && other < target)) {
        best_len = len;
        target = other;
      }
    }
    if (target >= 0) {
      for (int r : members[small]) group_of[r] = target;
      members[target].insert(members[target].end(), members[small].begin(), members[small].end());
      pts[target] = sortedUnion(pts[target], pts[small]);
    }
    for (int r : members[small])
      if (group_of[r] == small) group_of[r] = -1;
    members[small].clear();
    pts[small].clear();
  }
  std::vector<std::vector<int>> out;
  for (int g = 0; g < n; ++g) {
    if (members[g].empty()) continue;
    std::vector<int> m = members[g];
    std::sort(m.begin(), m.end());
    out.push_back(m);
  }
  std::sort(out.begin(), out.end(),
            [](const std::vector<int>& a, const std::vector<int>& b) { return a[0] < b[0]; });
  return out;
}

}  // namespace fclass

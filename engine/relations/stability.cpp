#include "engine/relations/stability.h"

#include <cstdio>

#include "engine/relations/part_geometry.h"

namespace fclass {

StabilityResult assessStability(const std::vector<Eigen::Vector2d>& connections,
                                const std::vector<Eigen::Vector2d>& footprint,
                                const Eigen::Vector2d& centre,
                                const std::vector<Eigen::Vector2d>& projection,
                                double max_centre_offset, double min_support_fraction) {
  StabilityResult r;
  char buf[200];
  if (connections.empty()) {
    r.reason = "no connection points";
    return r;
  }
  const std::vector<Eigen::Vector2d> hull = convexHull(connections);
  r.connection_area = polygonArea(hull);
  if (hull.size() == 1 || connections.size() == 1) {
    const double d = (connections[0] - centre).norm();
    r.centre_margin = -d;
    r.centre_inside = d <= max_centre_offset;
    if (!r.centre_inside) {
      std::snprintf(buf, sizeof buf,
                    "the single connection is %.3f m from the supported centre (at most %.3f m)", d,
                    max_centre_offset);
      r.reason = buf;
      return r;
    }
  } else if (hull.size() < 3 || r.connection_area <= 1e-8) {
    r.centre_margin = -1;
    r.reason = "the connection points are collinear: their polygon has no area";
    return r;
  } else {
    r.centre_margin = -signedDistanceConvex(hull, centre);
    r.centre_inside = r.centre_margin >= 0;
    if (!r.centre_inside) {
      std::snprintf(buf, sizeof buf,
                    "the supported centre lies %.3f m outside the polygon of the connection "
                    "points",
                    -r.centre_margin);
      r.reason = buf;
      return r;
    }
  }
  std::vector<Eigen::Vector2d> all = footprint;
  all.insert(all.end(), connections.begin(), connections.end());
  const std::vector<Eigen::Vector2d> foot = convexHull(all);
  int inside = 0;
  for (const Eigen::Vector2d& p : projection) inside += insideConvex(foot, p, 1e-3) ? 1 : 0;
  r.support_fraction = projection.empty() ? 0.0 : double(inside) / projection.size();
  if (r.support_fraction < min_support_fraction) {
    std::snprintf(buf, sizeof buf,
                  "only %.0f%% of the supported part's ground projection lies inside the "
                  "support polygon (at least %.0f%%)",
                  100 * r.support_fraction, 100 * min_support_fraction);
    r.reason = buf;
    return r;
  }
  r.stable = true;
  return r;
}

SupportGeometry supportGeometry(const SegmentedScan& scan, const std::vector<int>& support) {
  SupportGeometry g;
  for (int id : support) {
    const PrimitivePart& p = scan.parts.at(id);
    // A straight stick meets and stands at its ends; a bent one (a sled's runner, a
    // band round a base) along its length: its points tell, as a plate's do.
    if (p.kind == PartKind::kStick && !p.deformed) {
      const Eigen::Vector3d top = upperEnd(p), bottom = lowerEnd(p);
      g.tops.push_back(top);
      g.connections.emplace_back(top.x(), top.y());
      g.footprint.emplace_back(top.x(), top.y());
      g.footprint.emplace_back(bottom.x(), bottom.y());
      continue;
    }
    std::vector<Eigen::Vector2d> band, all;
    for (int i : p.point_indices) {
      const Eigen::Vector3d& q = scan.points[i];
      all.emplace_back(q.x(), q.y());
      if (q.z() >= p.max_z - kTopBand) band.emplace_back(q.x(), q.y());
    }
    if (all.empty()) {
      for (const Eigen::Vector3d& q : p.representative_points) all.emplace_back(q.x(), q.y());
      band = all;
    }
    for (const Eigen::Vector2d& q : convexHull(band)) {
      g.connections.push_back(q);
      g.tops.emplace_back(q.x(), q.y(), p.max_z);
    }
    for (const Eigen::Vector2d& q : convexHull(all)) g.footprint.push_back(q);
  }
  return g;
}

}  // namespace fclass

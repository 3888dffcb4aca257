#include "engine/parts/containers.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "engine/parts/circle_fit.h"

namespace fclass {
namespace {

bool isCurvedPlate(const PrimitivePart& p, int convexity) {
  return p.kind == PartKind::kPlate && p.deformed && p.convexity == convexity;
}

/// The inner surface: deformed and concave. Seen through the opening it is often only a
/// crescent, which the elongation test calls a (bent) stick, so either kind qualifies.
bool isConcaveSurface(const PrimitivePart& p) { return p.deformed && p.convexity == -1; }

/// The outer wall: a convex curved plate, or a convex bent stick fitted by a cylinder or
/// cone — the wall of a cup whose inside is a separate part is a band round its axis,
/// long for its width where the elongation test looks, and still a wall.
bool isOuterWall(const PrimitivePart& p) {
  if (isCurvedPlate(p, 1)) return true;
  const QuadricType t = p.quadric.type;
  return p.kind == PartKind::kStick && p.deformed && p.convexity == 1 &&
         (t == QuadricType::kCylinder || t == QuadricType::kCone);
}

bool axial(const QuadricFit& q) {
  return q.type == QuadricType::kCylinder || q.type == QuadricType::kCone;
}

/// Heights of points along `axis` from `origin`.
std::vector<double> heights(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& origin,
                            const Eigen::Vector3d& axis) {
  std::vector<double> h;
  h.reserve(pts.size());
  for (const auto& p : pts) h.push_back((p - origin).dot(axis));
  return h;
}

double percentile(std::vector<double> v, double f) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t k =
      std::min(v.size() - 1, static_cast<size_t>(std::floor(f * (v.size() - 1) + 0.5)));
  return v[k];
}

/// Fills the aperture and size of `c` from the rim of `pts` along `axis` through `origin`
/// (a point on the axis); `radius_hint` > 0 is used when the rim does not fit a circle.
void fitAperture(Container& c, const std::vector<Eigen::Vector3d>& pts,
                 const Eigen::Vector3d& origin, const Eigen::Vector3d& axis, double radius_hint,
                 const ContainerOptions& o) {
  const std::vector<double> h = heights(pts, origin, axis);
  const double top = percentile(h, 0.995), bottom = std::min(0.0, percentile(h, 0.005));
  c.height = top - bottom;  // from the support plane (h = 0) when standing on it
  const double band = std::max(o.rim_band_min, o.rim_band * c.height);
  std::vector<Eigen::Vector3d> rim;
  for (size_t i = 0; i < pts.size(); ++i)
    if (h[i] >= top - band && h[i] <= top + band / 2) rim.push_back(pts[i]);
  const Eigen::Vector3d axis_top = origin + top * axis;
  Circle3d circle = fitCircleWithNormal(rim, axis);
  const bool plausible = circle.valid && circle.radius > 0.2 * radius_hint &&
                         circle.radius < 2.0 * std::max(radius_hint, 1e-3) &&
                         (circle.center - axis_top).norm() < std::max(radius_hint, 0.01);
  c.aperture_normal = axis;
  if (plausible || radius_hint <= 0) {
    c.aperture_center = circle.valid ? circle.center : axis_top;
    c.aperture_radius = circle.valid ? circle.radius : 0;
  } else {
    c.aperture_center = axis_top;
    c.aperture_radius = radius_hint;
  }
  // Place the centre on the rim plane (the circle fit centres it at the rim points' mean).
  c.aperture_center += (top - (c.aperture_center - origin).dot(axis)) * axis;
  c.capacity = M_PI * c.aperture_radius * c.aperture_radius * c.height;
}

/// Axis of the outer part oriented upward (or, for a lying part, toward the inner part).
Eigen::Vector3d orientAxis(Eigen::Vector3d a, const Eigen::Vector3d& toward) {
  if (std::abs(a.z()) >= 0.5) return a.z() < 0 ? -a : a;
  return a.dot(toward) < 0 ? -a : a;
}

std::vector<Eigen::Vector3d> gather(const std::vector<Eigen::Vector3d>& points,
                                    const std::vector<int>& idx) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(idx.size());
  for (int i : idx) out.push_back(points[i]);
  return out;
}

/// True when the concave `inner` surface (points) looks like the inside of an open
/// container around `axis` through `origin` of the given `height`: a wall (its points
/// crowd toward the largest radius) or a deep inside (it reaches far below the rim).
bool seenThroughOpening(const std::vector<Eigen::Vector3d>& inner, const Eigen::Vector3d& origin,
                        const Eigen::Vector3d& axis, double height, const ContainerOptions& o) {
  std::vector<double> radii;
  radii.reserve(inner.size());
  for (const auto& p : inner) {
    Eigen::Vector3d d = p - origin;
    d -= d.dot(axis) * axis;
    radii.push_back(d.norm());
  }
  const double r95 = percentile(radii, 0.95);
  if (r95 > 0 && percentile(radii, 0.10) >= o.opening_min_wall_ratio * r95) return true;
  const std::vector<double> h = heights(inner, origin, axis);
  return percentile(h, 0.95) - percentile(h, 0.05) >= o.opening_min_depth_fraction * height;
}

}  // namespace

std::vector<Container> findContainers(const std::vector<PrimitivePart>& parts,
                                      const std::vector<PartRelation>& relations,
                                      const std::vector<Eigen::Vector3d>& points,
                                      const SpaceOracle* oracle, const ContainerOptions& o) {
  std::vector<Container> out;
  std::set<int> used;
  // (a) Convex outer + concave inner deformed plates in occlusion.
  for (const PartRelation& r : relations) {
    // Paper: an occlusion relation. On real data the rim often joins the two surfaces
    // without a depth jump, so adjacent (connected) pairs qualify too.
    if (r.connection == Connection::kDisconnected || r.min_distance > o.max_gap) continue;
    for (int flip = 0; flip < 2; ++flip) {
      const int io = flip ? r.b : r.a, ii = flip ? r.a : r.b;
      const PrimitivePart& outer = parts[io];
      const PrimitivePart& inner = parts[ii];
      if (!isOuterWall(outer) || !isConcaveSurface(inner)) continue;
      if (used.count(io) || used.count(ii)) continue;
      // The inner surface must lie inside the outer one.
      const QuadricFit& q = outer.quadric;
      Eigen::Vector3d axis = Eigen::Vector3d::UnitZ(), center = outer.centroid;
      double radius = 0;
      if (axial(q) || q.type == QuadricType::kSphere) {
        center = q.center;
        radius = q.radius;
        if (axial(q)) axis = q.axis;
        double mean_r = 0;
        for (int i : inner.point_indices) {
          Eigen::Vector3d d = points[i] - center;
          if (axial(q)) d -= d.dot(axis) * axis;
          mean_r += d.norm();
        }
        mean_r /= std::max<size_t>(1, inner.point_indices.size());
        if (mean_r > o.inner_radius_factor * radius) continue;
      } else if (q.type == QuadricType::kEllipsoid) {
        center = q.center;
        radius = q.semi_axes.maxCoeff();
      } else {
        continue;  // a flat-fitting outer surface wraps nothing
      }
      // The inner surface spans a good part of the outer one (not a speck next to it).
      if (inner.extents[0] < o.min_inner_extent_ratio * outer.extents[0]) continue;
      axis = orientAxis(axis.normalized(), inner.centroid - outer.centroid);
      Container c;
      c.parts = {io, ii};
      std::vector<int> idx = outer.point_indices;
      idx.insert(idx.end(), inner.point_indices.begin(), inner.point_indices.end());
      // Heights from the support plane when the axis is upright, else from the centre.
      Eigen::Vector3d origin = center;
      if (std::abs(axis.z()) >= 0.5) origin = center - (center.z() / axis.z()) * axis;
      // Both surfaces reach the rim: their tops along the axis agree.
      {
        const double top_outer =
            percentile(heights(gather(points, outer.point_indices), origin, axis), 0.99);
        const double top_inner =
            percentile(heights(gather(points, inner.point_indices), origin, axis), 0.99);
        const double bottom = percentile(heights(gather(points, idx), origin, axis), 0.01);
        const double tol = std::max(
            o.rim_band_min, o.rim_top_tolerance * (std::max(top_outer, top_inner) - bottom));
        if (std::abs(top_outer - top_inner) > tol) continue;
        if (!seenThroughOpening(gather(points, inner.point_indices), origin, axis,
                                top_outer - bottom, o))
          continue;
      }
      fitAperture(c, gather(points, idx), origin, axis, radius, o);
      c.outer_radius = radius > 0 ? radius : c.aperture_radius;
      c.aperture_found = true;
      used.insert(io);
      used.insert(ii);
      out.push_back(c);
    }
  }
  // (b) A single upright cylindrical (or conical) convex part with an opening on top.
  const double cos_tilt = std::cos(o.single_max_tilt_deg * M_PI / 180);
  for (const PrimitivePart& p : parts) {
    if (used.count(p.id) || !isCurvedPlate(p, 1) || !axial(p.quadric)) continue;
    Eigen::Vector3d axis = p.quadric.axis.normalized();
    if (std::abs(axis.z()) < cos_tilt) continue;
    if (axis.z() < 0) axis = -axis;
    // A tube, not a sliver of one: the points wrap at least `single_min_arc_deg` around
    // the axis and span at least `single_min_height_radii` radii along it.
    {
      const Eigen::Vector3d t0 =
          std::abs(axis.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
      const Eigen::Vector3d u = axis.cross(t0).normalized(), v = axis.cross(u);
      std::vector<char> bins(36, 0);
      double hmin = INFINITY, hmax = -INFINITY;
      for (int i : p.point_indices) {
        const Eigen::Vector3d d = points[i] - p.quadric.center;
        const double a = std::atan2(d.dot(v), d.dot(u));
        bins[std::min(35, static_cast<int>((a + M_PI) / (2 * M_PI) * 36))] = 1;
        hmin = std::min(hmin, d.dot(axis));
        hmax = std::max(hmax, d.dot(axis));
      }
      int covered = 0;
      for (char b : bins) covered += b;
      if (covered * 10.0 < o.single_min_arc_deg ||
          hmax - hmin < o.single_min_height_radii * p.quadric.radius)
        continue;
    }
    Container c;
    c.parts = {p.id};
    const Eigen::Vector3d origin = p.quadric.center - (p.quadric.center.z() / axis.z()) * axis;
    const std::vector<Eigen::Vector3d> pts = gather(points, p.point_indices);
    fitAperture(c, pts, origin, axis, p.quadric.radius, o);
    // The rim of the visible front arc is not a full circle: the cylinder's own radius
    // and axis describe the aperture better than a fit to it.
    const double top = (c.aperture_center - origin).dot(axis);
    c.aperture_center = origin + top * axis;
    c.aperture_radius = p.quadric.radius;
    c.outer_radius = p.quadric.radius;
    c.capacity = M_PI * c.aperture_radius * c.aperture_radius * c.height;
    c.aperture_found = false;
    if (oracle) {
      const double depth = std::max(0.01, 0.15 * c.height);
      const SpaceCensus census =
          oracle->censusCylinder(c.aperture_center - depth * axis, axis, 0.7 * c.aperture_radius,
                                 std::min(0.01, depth / 2), o.disc_step);
      c.aperture_found = census.freeFraction() >= o.open_free_fraction;
    }
    used.insert(p.id);
    out.push_back(c);
  }
  for (size_t i = 0; i < out.size(); ++i) out[i].id = static_cast<int>(i);
  return out;
}

}  // namespace fclass

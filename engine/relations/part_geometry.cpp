#include "engine/relations/part_geometry.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/monotone_chain.h"
#include "engine/core/scatter.h"

namespace fclass {

namespace {
double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

/// Akl–Toussaint: drops the points that lie inside the polygon of the extreme points
/// along x, x + y, y, y − x (both ways) by more than a rounding margin. None of them can
/// be a hull corner, and a part's points are mostly such: the sort below then sees the
/// outline's few, not thousands. Order of the kept points is preserved.
void dropInteriorPoints(std::vector<Eigen::Vector2d>& p) {
  if (p.size() < 64) return;
  // Extremes by support direction, counter-clockwise from -y: min y, max x−y, max x,
  // max x+y, max y, max y−x, min x, min x+y.
  const Eigen::Vector2d dirs[8] = {{0, -1}, {1, -1}, {1, 0},  {1, 1},
                                   {0, 1},  {-1, 1}, {-1, 0}, {-1, -1}};
  Eigen::Vector2d corner[8];
  double best[8];
  for (int d = 0; d < 8; ++d) best[d] = -std::numeric_limits<double>::infinity();
  double scale = 0;
  for (const Eigen::Vector2d& q : p) {
    scale = std::max(scale, q.cwiseAbs().maxCoeff());
    for (int d = 0; d < 8; ++d) {
      const double s = dirs[d].dot(q);
      if (s > best[d]) best[d] = s, corner[d] = q;
    }
  }
  if (!std::isfinite(scale)) return;
  std::vector<Eigen::Vector2d> poly;
  for (const Eigen::Vector2d& c : corner)
    if (poly.empty() || c != poly.back()) poly.push_back(c);
  while (poly.size() > 1 && poly.back() == poly.front()) poly.pop_back();
  if (poly.size() < 3) return;
  // Inside by a margin far above the hull's collinearity tolerance and the rounding of
  // these cross products (relative to the coordinates' magnitude squared).
  const double margin = 1e-9 * std::max(scale * scale, 1e-12);
  auto deepInside = [&](const Eigen::Vector2d& q) {
    for (size_t i = 0; i < poly.size(); ++i)
      if (!(cross(poly[i], poly[(i + 1) % poly.size()], q) > margin)) return false;
    return true;
  };
  p.erase(std::remove_if(p.begin(), p.end(), deepInside), p.end());
}

}  // namespace

std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> p) {
  dropInteriorPoints(p);
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y();
  });
  p.erase(std::unique(p.begin(), p.end(),
                      [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
                        return (a - b).norm() < 1e-12;
                      }),
          p.end());
  return monotoneChain(p, cross, 1e-14);
}

double polygonArea(const std::vector<Eigen::Vector2d>& poly) {
  double a = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& p = poly[i];
    const Eigen::Vector2d& q = poly[(i + 1) % poly.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return std::abs(a) / 2;
}

Eigen::Vector2d polygonCentroid(const std::vector<Eigen::Vector2d>& poly) {
  if (poly.empty()) return Eigen::Vector2d::Zero();
  double a = 0;
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& p = poly[i];
    const Eigen::Vector2d& q = poly[(i + 1) % poly.size()];
    const double w = p.x() * q.y() - q.x() * p.y();
    a += w;
    c += w * (p + q);
  }
  if (std::abs(a) <= 1e-12) {
    Eigen::Vector2d m = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2d& p : poly) m += p;
    return m / double(poly.size());
  }
  return c / (3 * a);
}

double signedDistanceConvex(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p) {
  if (hull.size() < 3) return std::numeric_limits<double>::infinity();
  double worst = -std::numeric_limits<double>::infinity();  // max over edges of outside distance
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d a = hull[i], b = hull[(i + 1) % hull.size()];
    const Eigen::Vector2d e = b - a;
    const double len = e.norm();
    if (len <= 0) continue;
    // outward normal of a CCW polygon's edge: (e.y, -e.x)
    const double d = ((p - a).x() * e.y() - (p - a).y() * e.x()) / len;
    worst = std::max(worst, d);
  }
  return worst;
}

bool insideConvex(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p,
                  double tolerance) {
  if (hull.size() < 3 || polygonArea(hull) <= 1e-12) return false;
  return signedDistanceConvex(hull, p) <= tolerance;
}

double undirectedAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double na = a.norm(), nb = b.norm();
  if (na <= 0 || nb <= 0) return 0;
  return std::acos(std::clamp(std::abs(a.dot(b)) / (na * nb), 0.0, 1.0));
}

double tiltFromUp(const Eigen::Vector3d& direction) {
  return undirectedAngle(direction, Eigen::Vector3d::UnitZ());
}

namespace {

/// The frame, rectangle and box of the scan points `points` (indices into scan.points,
/// at least one) into `s`: centroid, principal axes, the smallest rectangle of their
/// projection on the plane of the two largest axes (longer side first), extents and box
/// centre.
void frameOfPoints(const SegmentedScan& scan, const std::vector<int>& points, PartSetShape& s) {
  const double n = static_cast<double>(points.size());
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i : points) sum += scan.points[i];
  s.centroid = sum / n;
  Scatter3 scatter;
  for (int i : points) scatter.add(scan.points[i] - s.centroid);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(scatter.matrix() / n);
  for (int c = 0; c < 3; ++c) s.axes.col(c) = es.eigenvectors().col(2 - c);
  if (s.axes.determinant() < 0) s.axes.col(2) = -s.axes.col(2);
  // The smallest rectangle holding the projection on the plane of axes 0 and 1
  // (rotating calipers over its hull) gives axes 0 and 1, longer side first.
  std::vector<Eigen::Vector2d> flat;
  flat.reserve(points.size());
  for (int i : points) {
    const Eigen::Vector3d d = scan.points[i] - s.centroid;
    flat.emplace_back(d.dot(s.axes.col(0)), d.dot(s.axes.col(1)));
  }
  const std::vector<Eigen::Vector2d> hull = convexHull(flat);
  Eigen::Vector2d best_dir(1, 0);
  double best_area = std::numeric_limits<double>::infinity();
  for (size_t k = 0; hull.size() >= 3 && k < hull.size(); ++k) {
    const Eigen::Vector2d e = hull[(k + 1) % hull.size()] - hull[k];
    if (e.norm() < 1e-12) continue;
    const Eigen::Vector2d u = e.normalized(), v(-u.y(), u.x());
    double u0 = INFINITY, u1 = -INFINITY, v0 = INFINITY, v1 = -INFINITY;
    for (const Eigen::Vector2d& q : hull) {
      u0 = std::min(u0, q.dot(u)), u1 = std::max(u1, q.dot(u));
      v0 = std::min(v0, q.dot(v)), v1 = std::max(v1, q.dot(v));
    }
    const double area = (u1 - u0) * (v1 - v0);
    if (area < best_area - 1e-12) {
      best_area = area;
      best_dir = (u1 - u0 >= v1 - v0) ? u : v;  // the longer side first
    }
  }
  const Eigen::Vector3d a0 = best_dir.x() * s.axes.col(0) + best_dir.y() * s.axes.col(1);
  const Eigen::Vector3d a2 = s.axes.col(2);
  s.axes.col(0) = a0.normalized();
  s.axes.col(1) = a2.cross(s.axes.col(0)).normalized();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (int i : points) {
    const Eigen::Vector3d q = s.axes.transpose() * (scan.points[i] - s.centroid);
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  s.extents = hi - lo;
  s.box_center = s.centroid + s.axes * (0.5 * (lo + hi));
}

/// `normal` oriented upward (+z >= 0), or toward the sensor when nearly vertical.
Eigen::Vector3d orientNormal(const SegmentedScan& scan, Eigen::Vector3d normal,
                             const Eigen::Vector3d& at) {
  if (normal.z() < -1e-9) normal = -normal;
  if (std::abs(normal.z()) < 0.1 && normal.dot(scan.sensor_origin - at) < 0) normal = -normal;
  return normal;
}

}  // namespace

PartSetShape describeParts(const SegmentedScan& scan, const std::vector<int>& ids) {
  PartSetShape s;
  if (ids.empty()) return s;
  s.min_z = std::numeric_limits<double>::infinity();
  s.max_z = -std::numeric_limits<double>::infinity();
  s.sticks_only = true;
  Eigen::Vector3d stick_dir = Eigen::Vector3d::Zero();
  std::vector<int> points;
  for (int id : ids) {
    const PrimitivePart& p = scan.parts.at(id);
    s.area += p.area;
    s.min_z = std::min(s.min_z, p.min_z);
    s.max_z = std::max(s.max_z, p.max_z);
    if (p.kind != PartKind::kStick) s.sticks_only = false;
    Eigen::Vector3d d = p.direction;
    if (stick_dir.dot(d) < 0) d = -d;
    stick_dir += d;
    points.insert(points.end(), p.point_indices.begin(), p.point_indices.end());
  }
  s.point_count = static_cast<int>(points.size());
  if (points.empty()) {  // parts without points: use their own summaries
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int id : ids) sum += scan.parts[id].centroid;
    s.centroid = sum / double(ids.size());
    s.axes = scan.parts[ids[0]].axes;
    s.extents = scan.parts[ids[0]].extents;
    s.box_center = s.centroid;
  } else {
    frameOfPoints(scan, points, s);
  }
  const bool one_plate = ids.size() == 1 && scan.parts[ids[0]].kind == PartKind::kPlate;
  // A single plate keeps its own normal (toward the sensor, as fitted).
  s.normal =
      one_plate ? scan.parts[ids[0]].direction : orientNormal(scan, s.axes.col(2), s.centroid);
  if (one_plate && s.normal.z() < -1e-9) s.normal = -s.normal;
  if (s.sticks_only) {
    s.direction =
        stick_dir.norm() > 0 ? Eigen::Vector3d(stick_dir.normalized()) : Eigen::Vector3d::UnitZ();
    if (s.direction.z() < -1e-9) s.direction = -s.direction;
  } else {
    s.direction = s.normal;
  }
  return s;
}

PartSetShape describePoints(const SegmentedScan& scan, const std::vector<int>& points,
                            double area) {
  PartSetShape s;
  if (points.empty()) return s;
  s.area = area;
  s.point_count = static_cast<int>(points.size());
  s.min_z = std::numeric_limits<double>::infinity();
  s.max_z = -std::numeric_limits<double>::infinity();
  for (int i : points) {
    s.min_z = std::min(s.min_z, scan.points[i].z());
    s.max_z = std::max(s.max_z, scan.points[i].z());
  }
  frameOfPoints(scan, points, s);
  s.normal = orientNormal(scan, s.axes.col(2), s.centroid);
  s.direction = s.normal;
  return s;
}

double distanceToParts(const SegmentedScan& scan, const Eigen::Vector3d& p,
                       const std::vector<int>& ids, int max_points) {
  double best = std::numeric_limits<double>::infinity();
  for (int id : ids) {
    const std::vector<int>& idx = scan.parts.at(id).point_indices;
    if (idx.empty()) {
      best = std::min(best, (scan.parts[id].centroid - p).norm());
      continue;
    }
    const size_t stride = std::max<size_t>(1, idx.size() / std::max(1, max_points));
    size_t best_k = 0;
    double local = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < idx.size(); k += stride) {
      const double d = (scan.points[idx[k]] - p).squaredNorm();
      if (d < local) local = d, best_k = k;
    }
    // refine around the best strided sample
    const size_t lo = best_k >= stride ? best_k - stride : 0;
    const size_t hi = std::min(idx.size(), best_k + stride + 1);
    for (size_t k = lo; k < hi; ++k)
      local = std::min(local, (scan.points[idx[k]] - p).squaredNorm());
    best = std::min(best, std::sqrt(local));
  }
  return best;
}

Eigen::AlignedBox3d partsBounds(const SegmentedScan& scan, const std::vector<int>& ids) {
  Eigen::AlignedBox3d box;
  for (int id : ids) {
    const PrimitivePart& part = scan.parts.at(id);
    if (part.point_indices.empty()) box.extend(part.centroid);
    for (int i : part.point_indices) box.extend(scan.points[size_t(i)]);
  }
  return box;
}

double boundsGap(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
  const Eigen::Vector3d gap =
      (a.min() - b.max()).cwiseMax(b.min() - a.max()).cwiseMax(Eigen::Vector3d::Zero());
  return gap.norm();
}

Eigen::Vector3d closestPointOfParts(const SegmentedScan& scan, const Eigen::Vector3d& p,
                                    const std::vector<int>& ids, int max_points) {
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d out = p;
  for (int id : ids) {
    const std::vector<int>& idx = scan.parts.at(id).point_indices;
    const size_t stride = std::max<size_t>(1, idx.size() / std::max(1, max_points));
    for (size_t k = 0; k < idx.size(); k += stride) {
      const double d = (scan.points[idx[k]] - p).squaredNorm();
      if (d < best) best = d, out = scan.points[idx[k]];
    }
  }
  return out;
}

double partGap(const SegmentedScan& scan, int a, int b) {
  if (a == b) return 0;
  if (const PartRelation* r = scan.relation(a, b)) return r->min_distance;
  const PrimitivePart& pa = scan.parts.at(a);
  const std::vector<int>& idx = pa.point_indices;
  if (idx.empty()) return distanceToParts(scan, pa.centroid, {b});
  const size_t stride = std::max<size_t>(1, idx.size() / 300);
  double best = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < idx.size(); k += stride)
    best = std::min(best, distanceToParts(scan, scan.points[idx[k]], {b}, 300));
  return best;
}

Connection partConnection(const SegmentedScan& scan, int a, int b) {
  if (const PartRelation* r = scan.relation(a, b)) return r->connection;
  return Connection::kDisconnected;
}

bool isFlatStrip(const PrimitivePart& part) {
  return isFlatStrip(part, kFlatStripRatio, kFlatStripMinFill);
}

bool isFlatStrip(const PrimitivePart& part, double min_ratio, double min_fill) {
  return !part.deformed && isFlatAcross(part, min_ratio, min_fill);
}

bool isFlatAcross(const PrimitivePart& part, double min_ratio, double min_fill) {
  return part.kind == PartKind::kStick && part.extents(1) >= min_ratio * part.extents(2) &&
         part.area >= min_fill * part.extents(0) * part.extents(1);
}

Eigen::Vector3d upperEnd(const PrimitivePart& part) {
  if (part.representative_points.empty()) return part.centroid;
  Eigen::Vector3d best = part.representative_points[0];
  for (const Eigen::Vector3d& q : part.representative_points)
    if (q.z() > best.z()) best = q;
  return best;
}

Eigen::Vector3d lowerEnd(const PrimitivePart& part) {
  if (part.representative_points.empty()) return part.centroid;
  Eigen::Vector3d best = part.representative_points[0];
  for (const Eigen::Vector3d& q : part.representative_points)
    if (q.z() < best.z()) best = q;
  return best;
}

std::vector<Eigen::Vector2d> groundProjection(const SegmentedScan& scan,
                                              const std::vector<int>& ids, int n) {
  std::vector<Eigen::Vector2d> out;
  n = std::max(n, 1);
  for (int id : ids) {
    const PrimitivePart& p = scan.parts.at(id);
    if (p.kind == PartKind::kStick) {
      const Eigen::Vector3d a = lowerEnd(p), b = upperEnd(p);
      const int m = n * n;
      for (int i = 0; i < m; ++i) {
        const Eigen::Vector3d q = a + (b - a) * ((i + 0.5) / m);
        out.emplace_back(q.x(), q.y());
      }
      continue;
    }
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double u = ((i + 0.5) / n - 0.5) * p.extents(0);
        const double v = ((j + 0.5) / n - 0.5) * p.extents(1);
        const Eigen::Vector3d q = p.box_center + u * p.axes.col(0) + v * p.axes.col(1);
        out.emplace_back(q.x(), q.y());
      }
  }
  return out;
}

}  // namespace fclass

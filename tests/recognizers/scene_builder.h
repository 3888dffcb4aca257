// Test helper: builds SegmentedScans from constructed parts (sticks, plates, cylinders)
// with their points, so recognizers and relations are tested on known geometry.
// Object frame: +z up, metres.
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>
#include <vector>

#include "engine/model/design_pattern.h"
#include "engine/model/parameter.h"
#include "engine/parts/segmented_scan.h"

namespace fclass::test {

class SceneBuilder {
 public:
  SceneBuilder() { scan.sensor_origin = Eigen::Vector3d(0, -1.5, 1.2); }

  /// A stick from `a` to `b` (points on a ring of diameter `thickness`, every 5 mm).
  int stick(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double thickness) {
    return polyline({a, b}, thickness);
  }

  /// A (possibly bent) stick along the polyline `path`; with `near_half`, only the half
  /// of each ring facing the sensor (what a single view sees).
  int polyline(const std::vector<Eigen::Vector3d>& path, double thickness, bool near_half = false) {
    std::vector<Eigen::Vector3d> pts;
    double length = 0;
    for (size_t s = 0; s + 1 < path.size(); ++s) {
      const Eigen::Vector3d d = path[s + 1] - path[s];
      const double len = d.norm();
      length += len;
      const Eigen::Vector3d e = d / len, p = e.unitOrthogonal(), q = e.cross(p);
      const int n = std::max(2, int(len / 0.004));
      const int ring = near_half ? 32 : 8;  // a seen half ring: its sides too
      for (int i = 0; i <= n; ++i)
        for (int k = 0; k < ring; ++k) {
          const double ang = 2 * M_PI * k / ring;
          const Eigen::Vector3d out = std::cos(ang) * p + std::sin(ang) * q;
          const Eigen::Vector3d at = path[s] + d * (double(i) / n);
          if (near_half && out.dot(scan.sensor_origin - at) <= 0) continue;
          pts.push_back(at + 0.5 * thickness * out);
        }
    }
    PrimitivePart& part = add(pts, PartKind::kStick);
    part.length = length;
    part.thickness = thickness;
    part.deformed = path.size() > 2;
    part.area = M_PI * thickness * length;
    part.elongation = length / thickness;
    Eigen::Vector3d dir = part.axes.col(0);
    if (dir.z() < 0) dir = -dir;
    part.direction = dir;
    part.representative_points = {path.front(), path[path.size() / 2], path.back()};
    if (path.size() == 2) part.representative_points[1] = (path[0] + path[1]) / 2;
    return part.id;
  }

  /// A flat rectangular plate: centre, side directions u (length su) and v (sv).
  int plate(const Eigen::Vector3d& c, const Eigen::Vector3d& u, double su, const Eigen::Vector3d& v,
            double sv, double step = 0.01) {
    std::vector<Eigen::Vector3d> pts;
    const int nu = std::max(2, int(su / step)), nv = std::max(2, int(sv / step));
    for (int i = 0; i <= nu; ++i)
      for (int j = 0; j <= nv; ++j)
        pts.push_back(c + u.normalized() * su * (double(i) / nu - 0.5) +
                      v.normalized() * sv * (double(j) / nv - 0.5));
    PrimitivePart& part = add(pts, PartKind::kPlate);
    part.area = su * sv;
    part.length = std::max(su, sv);
    part.thickness = 0.002;
    Eigen::Vector3d n = u.cross(v).normalized();
    if (n.z() < -1e-9 || (std::abs(n.z()) < 1e-9 && n.dot(scan.sensor_origin - c) < 0)) n = -n;
    part.direction = n;
    part.axes.col(2) = n;
    part.elongation = std::max(su / sv, sv / su) + std::min(su / sv, sv / su);
    part.representative_points = {pts.front(), pts[size_t(nv)], pts.back()};
    return part.id;
  }

  /// The outside of an upright cylinder (base centre, radius, height), the half facing
  /// the sensor plus `extra_deg` on each side; fitted by a cylinder quadric.
  int cylinder(const Eigen::Vector3d& base, double radius, double height, double extra_deg = 30) {
    std::vector<Eigen::Vector3d> pts;
    Eigen::Vector3d view = scan.sensor_origin - base;
    view.z() = 0;
    const double a0 = std::atan2(view.y(), view.x());
    const double half = M_PI / 2 + extra_deg * M_PI / 180;
    const int na = 60, nz = std::max(2, int(height / 0.004));
    for (int i = 0; i <= na; ++i)
      for (int k = 0; k <= nz; ++k) {
        const double a = a0 - half + 2 * half * i / na;
        pts.push_back(base +
                      Eigen::Vector3d(radius * std::cos(a), radius * std::sin(a), height * k / nz));
      }
    PrimitivePart& part = add(pts, PartKind::kPlate);
    part.deformed = true;
    part.convexity = 1;
    part.area = 2 * half * radius * height;
    part.length = part.extents(0);
    part.quadric.type = QuadricType::kCylinder;
    part.quadric.center = base;
    part.quadric.axis = Eigen::Vector3d::UnitZ();
    part.quadric.radius = radius;
    part.deformation = 0.1;
    part.direction = (view.normalized());
    return part.id;
  }

  /// A part made of `pts` (a shape the builders above do not make: a moulded shell), its
  /// frame and extents those of their principal axes; `area` m², `deformed` as given.
  int cloud(const std::vector<Eigen::Vector3d>& pts, PartKind kind, double area, bool deformed) {
    PrimitivePart& part = add(pts, kind);
    part.area = area;
    part.deformed = deformed;
    part.deformation = deformed ? 0.1 : 0.0;
    part.length = part.extents(0);
    part.thickness = part.extents(2);
    part.direction = part.axes.col(2).z() < 0 ? Eigen::Vector3d(-part.axes.col(2))
                                              : Eigen::Vector3d(part.axes.col(2));
    return part.id;
  }

  /// Points that belong to no part (clutter, noise).
  void loosePoints(const std::vector<Eigen::Vector3d>& pts) {
    for (const Eigen::Vector3d& p : pts) {
      scan.points.push_back(p);
      scan.point_part.push_back(-1);
    }
  }

  void relate(int a, int b, Connection c, double gap = 0.0) {
    PartRelation r;
    r.a = std::min(a, b);
    r.b = std::max(a, b);
    r.connection = c;
    r.min_distance = gap;
    r.boundary_length = c == Connection::kDisconnected ? 0 : 10;
    scan.relations.push_back(r);
    std::sort(scan.relations.begin(), scan.relations.end(),
              [](const PartRelation& x, const PartRelation& y) {
                return x.a != y.a ? x.a < y.a : x.b < y.b;
              });
  }

  PrimitivePart& part(int id) { return scan.parts.at(id); }

  SegmentedScan scan;

 private:
  PrimitivePart& add(const std::vector<Eigen::Vector3d>& pts, PartKind kind) {
    PrimitivePart p;
    p.id = int(scan.parts.size());
    p.kind = kind;
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& q : pts) {
      p.point_indices.push_back(int(scan.points.size()));
      scan.points.push_back(q);
      scan.point_part.push_back(p.id);
      c += q;
    }
    c /= double(pts.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3d& q : pts) cov += (q - c) * (q - c).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    for (int k = 0; k < 3; ++k) p.axes.col(k) = es.eigenvectors().col(2 - k);
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
    p.min_z = 1e9;
    p.max_z = -1e9;
    for (const Eigen::Vector3d& q : pts) {
      const Eigen::Vector3d l = p.axes.transpose() * (q - c);
      lo = lo.cwiseMin(l);
      hi = hi.cwiseMax(l);
      p.min_z = std::min(p.min_z, q.z());
      p.max_z = std::max(p.max_z, q.z());
    }
    p.centroid = c;
    p.extents = hi - lo;
    p.box_center = c + p.axes * ((lo + hi) / 2);
    p.roughness = 0.0005;
    scan.parts.push_back(p);
    scan.part_cluster.push_back(0);
    return scan.parts.back();
  }
};

/// A design pattern with `realization`, `prior` and its realization's parameters at
/// their defaults, overridden by `numbers`.
inline DesignPattern pattern(const std::string& name, const std::string& realization, double prior,
                             const std::vector<ParamSpec>& specs,
                             const std::vector<std::pair<std::string, double>>& numbers = {}) {
  DesignPattern p;
  p.name = name;
  p.realization = realization;
  p.prior = prior;
  p.params = ParamSet::defaults(specs);
  for (const auto& [k, v] : numbers) {
    ParamValue pv = p.params.get(k);
    if (pv.type == ParamType::kQuantity || pv.type == ParamType::kDistribution) {
      pv.distribution.params = {v};
    } else {
      pv.number = v;
    }
    p.params.set(k, pv);
  }
  return p;
}

/// Sets a number/integer/boolean parameter, or the value of a quantity (SI).
inline void setNumber(ParamSet& set, const std::string& name, double v) {
  ParamValue pv = set.get(name);
  if (pv.type == ParamType::kQuantity)
    pv.distribution.params = {v};
  else
    pv.number = v;
  set.set(name, pv);
}

inline void setDistribution(ParamSet& set, const std::string& name, const Distribution& d) {
  ParamValue pv = set.get(name);
  pv.distribution = d;
  set.set(name, pv);
}

}  // namespace fclass::test

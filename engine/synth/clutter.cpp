#include "engine/synth/clutter.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/scanner/rng.h"
#include "engine/synth/primitives.h"

namespace fclass::synth {

namespace {

struct Stick {
  std::vector<Eigen::Vector3d> path;  ///< centre line, world frame
  double radius = 0.0;
};

/// Centre line from `a` to `b` (world frame), bent by `bend` radians into an arc that
/// bows sideways, horizontally perpendicular to the chord (any perpendicular when the
/// chord is vertical: along `side`).
std::vector<Eigen::Vector3d> centreLine(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                        double bend, const Eigen::Vector3d& side) {
  const int n = 12;
  std::vector<Eigen::Vector3d> pts;
  const Eigen::Vector3d chord = b - a;
  Eigen::Vector3d perp = chord.cross(Eigen::Vector3d::UnitZ());
  if (perp.norm() < 1e-6 * chord.norm()) perp = side;
  perp.normalize();
  // An arc of angle `bend` over the chord bulges by (1 - cos(bend/2)) / (2 sin(bend/2))
  // of the chord length; the points follow a circle through a and b.
  const double c = chord.norm();
  const double r = bend > 1e-6 ? 0.5 * c / std::sin(0.5 * bend) : 0.0;
  for (int i = 0; i <= n; ++i) {
    const double t = double(i) / n;
    double offset = 0;
    if (bend > 1e-6) {
      const double x = (t - 0.5) * c;  // along the chord from its middle
      offset = std::sqrt(std::max(0.0, r * r - x * x)) - r * std::cos(0.5 * bend);
    }
    pts.push_back(a + t * chord + offset * perp);
  }
  return pts;
}

double distanceToBox2d(const Eigen::Vector3d& p, const Eigen::AlignedBox3d& box) {
  const double dx = std::max({box.min().x() - p.x(), 0.0, p.x() - box.max().x()});
  const double dy = std::max({box.min().y() - p.y(), 0.0, p.y() - box.max().y()});
  return std::hypot(dx, dy);
}

double distance3d(const Stick& a, const Stick& b) {
  double best = INFINITY;
  for (const auto& p : a.path)
    for (const auto& q : b.path) best = std::min(best, (p - q).norm());
  return best;
}

bool inView(const Eigen::Vector3d& world, const ClutterView& v) {
  const Eigen::Vector3d p = v.pose.toSensor(world);
  const auto px = v.sensor.project(p);
  if (!px) return false;
  const double depth = v.sensor.depthOf(p.normalized(), p.norm());
  return px->x() >= v.margin_px && px->y() >= v.margin_px &&
         px->x() <= v.sensor.width - 1 - v.margin_px &&
         px->y() <= v.sensor.height - 1 - v.margin_px && depth > v.sensor.min_range_m &&
         depth < v.sensor.max_range_m;
}

/// A point on the object's surface at 15–85 % of its height whose triangle faces
/// outward (and toward the sensor, with a view), with that triangle's unit normal; false
/// after a few hundred draws find none.
bool surfacePoint(const TriangleMesh& object, size_t triangles, const Eigen::AlignedBox3d& box,
                  const std::optional<ClutterView>& view, Rng& rng, Eigen::Vector3d* point,
                  Eigen::Vector3d* normal) {
  for (int tries = 0; tries < 300; ++tries) {
    const Eigen::Vector3i& t =
        object.triangles[size_t(rng.uniformInt(0, std::int64_t(triangles) - 1))];
    const Eigen::Vector3d& a = object.vertices[size_t(t[0])];
    const Eigen::Vector3d& b = object.vertices[size_t(t[1])];
    const Eigen::Vector3d& c = object.vertices[size_t(t[2])];
    Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-12) continue;
    n.normalize();
    double u = rng.uniform01(), w = rng.uniform01();
    if (u + w > 1) u = 1 - u, w = 1 - w;
    const Eigen::Vector3d p = a + u * (b - a) + w * (c - a);
    const double rel = (p.z() - box.min().z()) / std::max(box.sizes().z(), 1e-9);
    const Eigen::Vector3d out(p.x() - box.center().x(), p.y() - box.center().y(), 0);
    // mostly horizontal and outward: a stick can rest against it from outside
    if (rel < 0.15 || rel > 0.85 || std::abs(n.z()) > 0.5 || n.dot(out) <= 0) continue;
    if (view && (view->pose.position - p).dot(n) <= 0) continue;
    *point = p;
    *normal = n;
    return true;
  }
  return false;
}

}  // namespace

Eigen::AlignedBox3d addClutterSticks(TriangleMesh& scene, const Eigen::AlignedBox3d& footprint,
                                     const ClutterOptions& options, std::uint64_t seed,
                                     const std::optional<ClutterView>& view) {
  Eigen::AlignedBox3d all;
  if (options.count <= 0) return all;
  const size_t object_triangles = scene.triangles.size();
  // Sticks and distances scale with objects smaller than furniture (0.5 m across):
  // beside a cup-sized object the sticks are pencils, beside furniture rods as thick as
  // its legs.
  const double scale =
      std::clamp(std::max(footprint.sizes().x(), footprint.sizes().y()) / 0.5, 0.3, 1.0);
  const double lo = scale * options.min_distance_m, hi = scale * options.max_distance_m;
  const double grow = hi;
  std::vector<Stick> placed;
  for (int k = 0; k < options.count; ++k) {
    // Stick k's own stream: the same stick whatever the count.
    Rng rng(deriveSeed(seed, std::uint64_t(k)));
    const bool standing = rng.uniform01() < options.standing_fraction;
    const bool bent = rng.uniform01() < options.bent_fraction;
    bool leaning = !standing && rng.uniform01() < options.leaning_fraction;
    const double radius =
        scale * (standing ? rng.uniform(0.012, 0.025) : rng.uniform(0.006, 0.015));
    const double length = scale * (standing ? rng.uniform(0.25, 0.6) : rng.uniform(0.3, 0.7));
    const double bend = bent ? rng.uniform(25.0, 70.0) * M_PI / 180.0 : 0.0;
    bool ok = false;
    Stick s;
    s.radius = radius;
    for (int attempt = 0; attempt < 2000 && !ok; ++attempt) {
      const double yaw = rng.uniform(0.0, 2 * M_PI);
      const Eigen::Vector3d side(std::cos(yaw), std::sin(yaw), 0);
      Eigen::Vector3d foot, top;
      if (leaning) {
        Eigen::Vector3d p, n;
        if (object_triangles == 0 ||
            !surfacePoint(scene, object_triangles, footprint, view, rng, &p, &n)) {
          leaning = false;  // no seen side to lean on: it lies free instead
          continue;
        }
        top = p + radius * n;  // the rod's side rests on the surface
        Eigen::Vector3d out(n.x(), n.y(), 0);
        out.normalize();
        const double reach = scale * rng.uniform(0.05, 0.3);
        foot = Eigen::Vector3d(top.x(), top.y(), radius) + reach * out;
        // the foot must be in the band: walk it out until it is
        for (int step = 0; step < 200 && distanceToBox2d(foot, footprint) < lo; ++step)
          foot += 0.02 * scale * out;
      } else {
        foot = Eigen::Vector3d(rng.uniform(footprint.min().x() - grow, footprint.max().x() + grow),
                               rng.uniform(footprint.min().y() - grow, footprint.max().y() + grow),
                               standing ? 0.0 : radius);
        if (standing) {
          top = foot + Eigen::Vector3d(0, 0, length);
        } else {
          const double rise = rng.uniform(10.0, 35.0) * M_PI / 180.0;
          top = foot + length * Eigen::Vector3d(std::cos(rise) * side.x(),
                                                std::cos(rise) * side.y(), std::sin(rise));
        }
      }
      s.path = centreLine(foot, top, bend, side);
      ok = true;
      const double d_foot = distanceToBox2d(foot, footprint);
      if (d_foot < lo || d_foot > hi) ok = false;
      size_t seen = 0;
      for (size_t i = 0; ok && i < s.path.size(); ++i) {
        const Eigen::Vector3d& p = s.path[i];
        if (p.z() < 0) ok = false;
        if (!leaning) {
          const double d = distanceToBox2d(p, footprint);
          if (d < lo || d > hi) ok = false;
        }
        seen += view && inView(p, *view) ? 1 : 0;
      }
      // In view: the foot and at least 60 % of the centre line (the image border may cut
      // a tall one, as it would in a room).
      if (view && (!inView(foot, *view) || seen < 0.6 * double(s.path.size()))) ok = false;
      for (const Stick& other : placed)
        if (ok && distance3d(s, other) < s.radius + other.radius + options.min_gap_m) ok = false;
    }
    if (!ok) {
      throw InputError("clutter: could not place stick " + std::to_string(k) + " of " +
                       std::to_string(options.count) + " within " + std::to_string(lo) + "-" +
                       std::to_string(hi) + " m of the object, in view, apart from the others");
    }
    const std::string part = "stick_" + std::to_string(k);
    addTube(scene, part, s.path, radius, standing ? 12 : 8);
    all.extend(scene.partBounds(scene.partId(part)));
    placed.push_back(std::move(s));
  }
  return all;
}

}  // namespace fclass::synth

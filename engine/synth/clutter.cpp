#include "engine/synth/clutter.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/synth/primitives.h"

namespace fclass::synth {

namespace {

struct Stick {
  std::vector<Eigen::Vector3d> path;  ///< centre line, world frame
  double radius = 0.0;
};

// Centre line of a stick of `length`, bent by `bend` radians, in its own frame: along x,
// centred on the origin, lying at height `radius`.
std::vector<Eigen::Vector3d> centreLine(double length, double bend, double radius) {
  std::vector<Eigen::Vector3d> pts;
  const int n = 12;
  if (bend < 1e-6) {
    for (int i = 0; i <= n; ++i) pts.emplace_back(-0.5 * length + length * i / n, 0, radius);
    return pts;
  }
  const double r = length / bend;  // arc radius
  for (int i = 0; i <= n; ++i) {
    const double a = -0.5 * bend + bend * i / n;
    pts.emplace_back(r * std::sin(a), r * (1 - std::cos(a)) - 0.5 * r * (1 - std::cos(0.5 * bend)),
                     radius);
  }
  return pts;
}

double distanceToBox2d(const Eigen::Vector3d& p, const Eigen::AlignedBox3d& box) {
  const double dx = std::max({box.min().x() - p.x(), 0.0, p.x() - box.max().x()});
  const double dy = std::max({box.min().y() - p.y(), 0.0, p.y() - box.max().y()});
  return std::hypot(dx, dy);
}

double distance2d(const Stick& a, const Stick& b) {
  double best = INFINITY;
  for (const auto& p : a.path) {
    for (const auto& q : b.path) best = std::min(best, std::hypot(p.x() - q.x(), p.y() - q.y()));
  }
  return best;
}

}  // namespace

Eigen::AlignedBox3d addClutterSticks(TriangleMesh& scene, const Eigen::AlignedBox3d& footprint,
                                     const ClutterOptions& options, Rng& rng) {
  Eigen::AlignedBox3d all;
  if (options.count <= 0) return all;
  const Eigen::Vector3d size = footprint.sizes();
  // A band about half the object's size (8-40 cm), wider when many sticks must fit.
  const double ring = options.ring_m > 0
                          ? options.ring_m
                          : std::max(std::clamp(0.5 * std::max(size.x(), size.y()), 0.08, 0.4),
                                     0.04 * std::sqrt(static_cast<double>(options.count)));
  // Sample positions in the footprint grown by gap + ring; reject what comes too close.
  const double grow = options.min_gap_m + ring;
  std::vector<Stick> placed;
  const int max_attempts = 500 * options.count + 2000;
  int attempts = 0;
  while (static_cast<int>(placed.size()) < options.count) {
    if (++attempts > max_attempts) {
      throw InputError("clutter: could not place " + std::to_string(options.count) +
                       " sticks without touching the object or each other (placed " +
                       std::to_string(placed.size()) + ")");
    }
    const bool pencil = rng.uniform01() < 0.5;
    const double length = pencil ? rng.uniform(0.13, 0.19) : rng.uniform(0.06, 0.09);
    const double radius = pencil ? 0.0035 : 0.005;
    const bool bent = rng.uniform01() < options.deformed_fraction;
    const double bend = bent ? rng.uniform(25.0, 70.0) * M_PI / 180.0 : 0.0;
    const double yaw = rng.uniform(0.0, 2 * M_PI);
    const Eigen::Vector3d centre(
        rng.uniform(footprint.min().x() - grow, footprint.max().x() + grow),
        rng.uniform(footprint.min().y() - grow, footprint.max().y() + grow), 0.0);
    Stick s;
    s.radius = radius;
    const Eigen::Matrix3d rot = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).matrix();
    for (const auto& p : centreLine(length, bend, radius)) s.path.push_back(centre + rot * p);
    bool ok = true;
    for (const auto& p : s.path) {
      if (distanceToBox2d(p, footprint) < radius + options.min_gap_m) ok = false;
    }
    for (const Stick& other : placed) {
      if (ok && distance2d(s, other) < s.radius + other.radius + options.min_gap_m) ok = false;
    }
    if (!ok) continue;
    const std::string part = "stick_" + std::to_string(placed.size());
    addTube(scene, part, s.path, radius, pencil ? 6 : 12);
    all.extend(scene.partBounds(scene.partId(part)));
    placed.push_back(std::move(s));
  }
  return all;
}

}  // namespace fclass::synth

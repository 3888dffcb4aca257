// An analytic ray-cast range image of a mug-like scene for the parts tests: a ground
// square, an open cylindrical cup (outer wall, rim, inner wall, inner bottom), an
// optional lid and an optional C-shaped handle made of three sticks. Organized pinhole
// grid in the sensor frame (x right, y down, z forward, metres) with per-pixel truth
// labels.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "engine/io/scan.h"

namespace fclass::test {

enum MugLabel : int { kGround = 0, kOuter = 1, kInner = 2, kHandle = 3, kLid = 4 };

struct MugScene {
  double r_outer = 0.04, r_inner = 0.036, height = 0.10, bottom = 0.008;
  bool lid = false;
  bool handle = true;
  double handle_radius = 0.006;
  // Camera: distance from the cup's mid-height, elevation and azimuth (rad; azimuth 0
  // looks along +x, i.e. from -x; the handle is at +y).
  double distance = 0.6, elevation = 0.5, azimuth = 0.0;
  int width = 320, height_px = 240;
  double fx = 525.0 / 2, fy = 525.0 / 2;
  double noise = 0.0005;  ///< m, depth noise along the ray
  unsigned seed = 7;
};

namespace detail {

struct Hit {
  double t = std::numeric_limits<double>::infinity();
  int label = -1;
};

inline void consider(Hit& h, double t, int label) {
  if (t > 1e-6 && t < h.t) {
    h.t = t;
    h.label = label;
  }
}

// Finite cylinder surface (no caps) around axis c + s·a, s in [0, len].
inline void cylinder(Hit& h, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                     const Eigen::Vector3d& c, const Eigen::Vector3d& a, double len, double r,
                     int label) {
  const Eigen::Vector3d oc = o - c;
  const Eigen::Vector3d dp = d - d.dot(a) * a, op = oc - oc.dot(a) * a;
  const double A = dp.squaredNorm(), B = 2 * dp.dot(op), C = op.squaredNorm() - r * r;
  const double disc = B * B - 4 * A * C;
  if (A < 1e-15 || disc < 0) return;
  for (double sgn : {-1.0, 1.0}) {
    const double t = (-B + sgn * std::sqrt(disc)) / (2 * A);
    const double s = (oc + t * d).dot(a);
    if (s >= 0 && s <= len) consider(h, t, label);
  }
}

// Horizontal disc / annulus at height z about the vertical axis through (0, 0).
inline void annulus(Hit& h, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double z, double r0,
                    double r1, int label) {
  if (std::abs(d.z()) < 1e-12) return;
  const double t = (z - o.z()) / d.z();
  const Eigen::Vector3d p = o + t * d;
  const double rho = p.head<2>().norm();
  if (rho >= r0 && rho <= r1) consider(h, t, label);
}

}  // namespace detail

/// Renders the scene; `labels` (optional) receives one MugLabel per pixel (-1 = no hit).
/// The returned transform maps sensor-frame points to the scene (object) frame.
inline Scan renderMug(const MugScene& m, std::vector<int>* labels = nullptr,
                      Eigen::Isometry3d* sensor_to_object = nullptr) {
  const Eigen::Vector3d target(0, 0, m.height / 2);
  const Eigen::Vector3d eye =
      target + m.distance * Eigen::Vector3d(-std::cos(m.elevation) * std::cos(m.azimuth),
                                            -std::cos(m.elevation) * std::sin(m.azimuth),
                                            std::sin(m.elevation));
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d xs = f.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d ys = f.cross(xs);
  Eigen::Matrix3d R;  // sensor -> object rotation (columns: sensor axes in the object frame)
  R.col(0) = xs;
  R.col(1) = ys;
  R.col(2) = f;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = eye;
  if (sensor_to_object) *sensor_to_object = T;

  Scan scan;
  scan.width = m.width;
  scan.height = m.height_px;
  scan.points.resize(static_cast<size_t>(m.width) * m.height_px);
  if (labels) labels->assign(scan.points.size(), -1);
  std::mt19937 gen(m.seed);
  std::normal_distribution<double> noise(0.0, m.noise > 0 ? m.noise : 1.0);
  const double cx = m.width / 2.0 - 0.5, cy = m.height_px / 2.0 - 0.5;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const double hx = m.r_outer + 0.025;  // handle's vertical stick, at +y
  for (int v = 0; v < m.height_px; ++v)
    for (int u = 0; u < m.width; ++u) {
      const Eigen::Vector3d ds((u - cx) / m.fx, (v - cy) / m.fy, 1.0);
      const Eigen::Vector3d d = (R * ds).normalized();
      detail::Hit h;
      // Ground square 1 m wide.
      if (std::abs(d.z()) > 1e-12) {
        const double t = -eye.z() / d.z();
        const Eigen::Vector3d p = eye + t * d;
        if (std::abs(p.x()) < 0.5 && std::abs(p.y()) < 0.5) detail::consider(h, t, kGround);
      }
      detail::cylinder(h, eye, d, Eigen::Vector3d::Zero(), up, m.height, m.r_outer, kOuter);
      detail::cylinder(h, eye, d, Eigen::Vector3d(0, 0, m.bottom), up, m.height - m.bottom,
                       m.r_inner, kInner);
      detail::annulus(h, eye, d, m.height, m.r_inner, m.r_outer, kOuter);
      detail::annulus(h, eye, d, m.bottom, 0, m.r_inner, kInner);
      if (m.lid) detail::annulus(h, eye, d, m.height, 0, m.r_inner, kLid);
      if (m.handle) {
        const double hr = m.handle_radius;
        detail::cylinder(h, eye, d, Eigen::Vector3d(0, m.r_outer - 0.003, 0.075),
                         Eigen::Vector3d::UnitY(), hx - m.r_outer + 0.003, hr, kHandle);
        detail::cylinder(h, eye, d, Eigen::Vector3d(0, m.r_outer - 0.003, 0.025),
                         Eigen::Vector3d::UnitY(), hx - m.r_outer + 0.003, hr, kHandle);
        detail::cylinder(h, eye, d, Eigen::Vector3d(0, hx, 0.025), up, 0.05, hr, kHandle);
      }
      const size_t idx = static_cast<size_t>(v) * m.width + u;
      if (!std::isfinite(h.t)) {
        scan.points[idx] = Eigen::Vector3f(nan, nan, nan);
        continue;
      }
      const double t = h.t + (m.noise > 0 ? noise(gen) : 0.0);
      const Eigen::Vector3d ps = ds.normalized() * t;  // sensor frame
      scan.points[idx] = ps.cast<float>();
      if (labels) (*labels)[idx] = h.label;
    }
  return scan;
}

}  // namespace fclass::test

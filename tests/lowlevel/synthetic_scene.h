// A tiny analytic ray caster for known-answer tests and benchmarks of the low level:
// a pinhole camera (Kinect-like 640×480, f = 525 px) over a world with +z up made of
// a ground plane, axis-aligned boxes, vertical cylinders and thin vertical plates.
// Depth noise σ = noise_k · z² along the ray and random dropouts, from a fixed seed.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "engine/io/scan.h"

namespace fclass::test {

struct Box {
  Eigen::Vector3d min, max;  ///< m, world frame
};
struct Cylinder {
  Eigen::Vector2d center;  ///< m, world x, y
  double radius = 0.05;
  double z0 = 0, z1 = 0.1;
};

struct SyntheticScene {
  bool ground = true;  ///< the plane z = 0
  /// Ground limited to |x|, |y| ≤ ground_half_size (m); 0 = infinite.
  double ground_half_size = 0;
  std::vector<Box> boxes;
  std::vector<Cylinder> cylinders;

  // Camera.
  int width = 640, height = 480;
  double f = 525, cx = 319.5, cy = 239.5;
  Eigen::Vector3d eye = Eigen::Vector3d(0, -1.0, 0.8);  ///< m, world
  Eigen::Vector3d target = Eigen::Vector3d(0, 0, 0.1);  ///< m, world

  double noise_k = 0;  ///< 1/m: σ = noise_k · z²
  double dropout = 0;  ///< probability of a hole per pixel
  std::uint32_t seed = 7;

  /// Sensor rotation: columns = sensor x (right), y (down), z (forward) in world axes.
  Eigen::Matrix3d rotation() const {
    const Eigen::Vector3d fwd = (target - eye).normalized();
    const Eigen::Vector3d right = fwd.cross(Eigen::Vector3d::UnitZ()).normalized();
    const Eigen::Vector3d down = fwd.cross(right);
    Eigen::Matrix3d r;
    r.col(0) = right;
    r.col(1) = down;
    r.col(2) = fwd;
    return r;
  }
  /// World +z expressed in the sensor frame (the true up vector).
  Eigen::Vector3d upInSensor() const { return rotation().transpose() * Eigen::Vector3d::UnitZ(); }
  /// The ground plane z = 0 in the sensor frame: normal (up) and offset d with n·p + d = 0.
  double groundOffsetInSensor() const { return eye.z(); }

  /// What each pixel hit: -1 nothing, 0 ground, 1 + k box k, 1 + boxes + k cylinder k.
  std::vector<int> hit;

  Scan render() {
    Scan s;
    s.width = width;
    s.height = height;
    s.points.assign(static_cast<std::size_t>(width) * height,
                    Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
    hit.assign(s.points.size(), -1);
    const Eigen::Matrix3d r = rotation();
    std::mt19937 rng(seed);
    std::normal_distribution<double> gauss(0, 1);
    std::uniform_real_distribution<double> uni(0, 1);
    for (int v = 0; v < height; ++v) {
      for (int u = 0; u < width; ++u) {
        const Eigen::Vector3d ds((u - cx) / f, (v - cy) / f, 1);  // z = 1 in sensor frame
        const Eigen::Vector3d dw = r * ds;
        double best = std::numeric_limits<double>::infinity();
        int what = -1;
        if (ground && dw.z() < 0) {
          const double t = -eye.z() / dw.z();
          const Eigen::Vector3d p = eye + t * dw;
          if (ground_half_size <= 0 ||
              (std::abs(p.x()) <= ground_half_size && std::abs(p.y()) <= ground_half_size))
            best = t, what = 0;
        }
        for (std::size_t k = 0; k < boxes.size(); ++k) {
          double t0 = 0, t1 = std::numeric_limits<double>::infinity();
          bool miss = false;
          for (int a = 0; a < 3 && !miss; ++a) {
            if (std::abs(dw(a)) < 1e-12) {
              if (eye(a) < boxes[k].min(a) || eye(a) > boxes[k].max(a)) miss = true;
              continue;
            }
            double ta = (boxes[k].min(a) - eye(a)) / dw(a), tb = (boxes[k].max(a) - eye(a)) / dw(a);
            if (ta > tb) std::swap(ta, tb);
            t0 = std::max(t0, ta), t1 = std::min(t1, tb);
            if (t0 > t1) miss = true;
          }
          if (!miss && t0 > 0 && t0 < best) best = t0, what = 1 + static_cast<int>(k);
        }
        for (std::size_t k = 0; k < cylinders.size(); ++k) {
          const Cylinder& c = cylinders[k];
          const Eigen::Vector2d o(eye.x() - c.center.x(), eye.y() - c.center.y());
          const Eigen::Vector2d d(dw.x(), dw.y());
          const double qa = d.squaredNorm(), qb = 2 * o.dot(d),
                       qc = o.squaredNorm() - c.radius * c.radius;
          const double disc = qb * qb - 4 * qa * qc;
          if (qa < 1e-12 || disc < 0) continue;
          const double t = (-qb - std::sqrt(disc)) / (2 * qa);
          const double z = eye.z() + t * dw.z();
          if (t > 0 && z >= c.z0 && z <= c.z1 && t < best)
            best = t, what = 1 + static_cast<int>(boxes.size() + k);
          // Top cap.
          if (std::abs(dw.z()) > 1e-12) {
            const double tc = (c.z1 - eye.z()) / dw.z();
            const Eigen::Vector3d pc = eye + tc * dw;
            if (tc > 0 && tc < best &&
                (Eigen::Vector2d(pc.x(), pc.y()) - c.center).norm() <= c.radius)
              best = tc, what = 1 + static_cast<int>(boxes.size() + k);
          }
        }
        const double n1 = gauss(rng), drop = uni(rng);
        if (what < 0 || drop < dropout) continue;
        // Sensor z of the hit is `best` (ds has z = 1); noise along the ray.
        const double z = best * (1 + noise_k * best * n1);
        const std::size_t i = static_cast<std::size_t>(v) * width + u;
        s.points[i] = (ds * z).cast<float>();
        hit[i] = what;
      }
    }
    return s;
  }
};

}  // namespace fclass::test

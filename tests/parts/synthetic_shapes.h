// Synthetic point sets with known geometry for the parts tests (object frame, metres).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

namespace fclass::test {

/// Deterministic Gaussian noise source.
struct Noise {
  explicit Noise(unsigned seed, double sigma) : gen(seed), dist(0.0, sigma) {}
  std::mt19937 gen;
  std::normal_distribution<double> dist;
  Eigen::Vector3d operator()() { return {dist(gen), dist(gen), dist(gen)}; }
};

/// A rotation that is not aligned with any axis.
inline Eigen::Matrix3d oblique() {
  return (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 1, 0).normalized()))
      .toRotationMatrix();
}

/// A w × h rectangle in the x-y plane centred at the origin, sampled every `step`
/// (inclusive edges), then rotated by R and moved to `at`.
inline std::vector<Eigen::Vector3d> rectangle(double w, double h, double step,
                                              const Eigen::Matrix3d& R, const Eigen::Vector3d& at,
                                              double sigma = 0, unsigned seed = 1) {
  Noise n(seed, sigma > 0 ? sigma : 1);
  std::vector<Eigen::Vector3d> pts;
  const int nx = static_cast<int>(std::lround(w / step)),
            ny = static_cast<int>(std::lround(h / step));
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j <= ny; ++j) {
      Eigen::Vector3d p(-w / 2 + i * w / nx, -h / 2 + j * h / ny, 0);
      if (sigma > 0) p += n();
      pts.push_back(R * p + at);
    }
  return pts;
}

/// The patch of a cylinder of radius r about the z axis spanning angles [-half, half]
/// around +x (facing +x), z in [-h/2, h/2], sampled every `step` along the surface.
inline std::vector<Eigen::Vector3d> cylinderPatch(double r, double half_angle, double h,
                                                  double step, double sigma = 0,
                                                  unsigned seed = 2) {
  Noise n(seed, sigma > 0 ? sigma : 1);
  std::vector<Eigen::Vector3d> pts;
  const int na = static_cast<int>(std::lround(2 * half_angle * r / step));
  const int nz = static_cast<int>(std::lround(h / step));
  for (int i = 0; i <= na; ++i)
    for (int k = 0; k <= nz; ++k) {
      const double a = -half_angle + 2 * half_angle * i / na;
      Eigen::Vector3d p(r * std::cos(a), r * std::sin(a), -h / 2 + h * k / nz);
      if (sigma > 0) p += n();
      pts.push_back(p);
    }
  return pts;
}

inline std::vector<int> allIndices(size_t n) {
  std::vector<int> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = static_cast<int>(i);
  return v;
}

}  // namespace fclass::test

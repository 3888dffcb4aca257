// Synthetic point sets with known geometry for the parts tests (object frame, metres).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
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

/// Points every `step` over the parallelogram at `corner` spanned by the side vectors
/// `u` and `v` (m; inclusive edges, at least one step along each side).
inline std::vector<Eigen::Vector3d> parallelogram(const Eigen::Vector3d& corner,
                                                  const Eigen::Vector3d& u,
                                                  const Eigen::Vector3d& v, double step = 0.008) {
  std::vector<Eigen::Vector3d> pts;
  const int nu = std::max(1, static_cast<int>(u.norm() / step)),
            nv = std::max(1, static_cast<int>(v.norm() / step));
  for (int i = 0; i <= nu; ++i)
    for (int j = 0; j <= nv; ++j)
      pts.push_back(corner + u * (static_cast<double>(i) / nu) + v * (static_cast<double>(j) / nv));
  return pts;
}

/// A tub chair moulded in one piece, every 8 mm: a 0.46 x 0.44 m seat at 0.42 m, a back
/// 0.4 m high rising from its rear edge (y = 0.22 m) and an arm 0.2 m high along each
/// side (x = ±0.23 m).
inline std::vector<Eigen::Vector3d> tubChair() {
  std::vector<Eigen::Vector3d> pts =
      parallelogram({-0.23, -0.22, 0.42}, {0.46, 0, 0}, {0, 0.44, 0});
  for (const auto& face : {parallelogram({-0.23, 0.22, 0.42}, {0.46, 0, 0}, {0, 0.04, 0.4}),
                           parallelogram({-0.23, -0.22, 0.42}, {0, 0.44, 0}, {0, 0, 0.2}),
                           parallelogram({0.23, -0.22, 0.42}, {0, 0.44, 0}, {0, 0, 0.2})})
    pts.insert(pts.end(), face.begin(), face.end());
  return pts;
}

/// A level ring about the z axis at height `z` between radii `inner` and `outer` (m),
/// every `step` along and across it (a foot ring round an empty middle).
inline std::vector<Eigen::Vector3d> levelRing(double inner, double outer, double z,
                                              double step = 0.008) {
  std::vector<Eigen::Vector3d> pts;
  for (double r = inner; r <= outer; r += step)
    for (int k = 0; k < static_cast<int>(2 * M_PI * r / step); ++k)
      pts.emplace_back(r * std::cos(k * step / r), r * std::sin(k * step / r), z);
  return pts;
}

inline std::vector<int> allIndices(size_t n) {
  std::vector<int> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = static_cast<int>(i);
  return v;
}

}  // namespace fclass::test

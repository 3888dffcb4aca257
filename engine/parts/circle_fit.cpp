#include "engine/parts/circle_fit.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "engine/core/scatter.h"
#include "engine/parts/least_squares.h"

namespace fclass {

namespace {

/// The points projected on the plane through their mean with unit normal `n` (in-plane
/// axes u, v) and the algebraic (Kasa) circle through them: (cx, cy, r) in u, v. False
/// when no circle fits.
bool algebraicCircle(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& n,
                     Eigen::Vector3d& mean, Eigen::Vector3d& u, Eigen::Vector3d& v,
                     std::vector<Eigen::Vector2d>& q, Eigen::Vector3d& circle) {
  mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  const Eigen::Vector3d t =
      std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  u = n.cross(t).normalized();
  v = n.cross(u);
  q.clear();
  q.reserve(pts.size());
  for (const auto& p : pts) q.emplace_back((p - mean).dot(u), (p - mean).dot(v));
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const auto& p : q) {
    const Eigen::Vector3d row(p.x(), p.y(), 1.0);
    A += row * row.transpose();
    b -= row * p.squaredNorm();
  }
  const Eigen::Vector3d s = A.ldlt().solve(b);
  if (!s.allFinite()) return false;
  const double r2 = s[0] * s[0] / 4 + s[1] * s[1] / 4 - s[2];
  if (!(r2 > 0)) return false;
  circle = Eigen::Vector3d(-s[0] / 2, -s[1] / 2, std::sqrt(r2));
  return true;
}

}  // namespace

Circle3d fitCircleAlgebraic(const std::vector<Eigen::Vector3d>& pts,
                            const Eigen::Vector3d& normal_in) {
  Circle3d c;
  if (pts.size() < 3 || !(normal_in.norm() > 0)) return c;
  const Eigen::Vector3d n = normal_in.normalized();
  Eigen::Vector3d mean, u, v, x;
  std::vector<Eigen::Vector2d> q;
  if (!algebraicCircle(pts, n, mean, u, v, q, x)) return c;
  double ss = 0;
  for (const auto& p : q) ss += std::pow((p - x.head<2>()).norm() - x[2], 2);
  c.valid = true;
  c.center = mean + x[0] * u + x[1] * v;
  c.normal = n;
  c.radius = x[2];
  c.rms = std::sqrt(ss / static_cast<double>(q.size()));
  return c;
}

Circle3d fitCircleWithNormal(const std::vector<Eigen::Vector3d>& pts,
                             const Eigen::Vector3d& normal_in) {
  Circle3d c;
  if (pts.size() < 3 || !(normal_in.norm() > 0)) return c;
  const Eigen::Vector3d n = normal_in.normalized();
  Eigen::Vector3d mean, u, v, start;
  std::vector<Eigen::Vector2d> q;
  if (!algebraicCircle(pts, n, mean, u, v, q, start)) return c;
  Eigen::VectorXd x = start;
  const int m = static_cast<int>(q.size());
  auto res = [&](const Eigen::VectorXd& xx, Eigen::VectorXd& r) {
    if (!(xx[2] > 0)) return false;
    for (int i = 0; i < m; ++i) r[i] = (q[i] - xx.head<2>()).norm() - xx[2];
    return true;
  };
  double rms = 0;
  x = levenbergMarquardt(res, x, m, 40, &rms);
  c.valid = std::isfinite(rms);
  c.center = mean + x[0] * u + x[1] * v;
  c.normal = n;
  c.radius = x[2];
  c.rms = rms;
  return c;
}

Circle3d fitCircle(const std::vector<Eigen::Vector3d>& pts) {
  if (pts.size() < 3) return {};
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  Scatter3 scatter;
  for (const auto& p : pts) scatter.add(p - mean);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(scatter.matrix());
  return fitCircleWithNormal(pts, es.eigenvectors().col(0));
}

}  // namespace fclass

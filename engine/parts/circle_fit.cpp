#include "engine/parts/circle_fit.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "engine/core/scatter.h"
#include "engine/parts/least_squares.h"

namespace fclass {

Circle3d fitCircleWithNormal(const std::vector<Eigen::Vector3d>& pts,
                             const Eigen::Vector3d& normal_in) {
  Circle3d c;
  if (pts.size() < 3 || !(normal_in.norm() > 0)) return c;
  const Eigen::Vector3d n = normal_in.normalized();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  const Eigen::Vector3d t =
      std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d u = n.cross(t).normalized(), v = n.cross(u);
  std::vector<Eigen::Vector2d> q;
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
  if (!s.allFinite()) return c;
  const double r2 = s[0] * s[0] / 4 + s[1] * s[1] / 4 - s[2];
  if (!(r2 > 0)) return c;
  Eigen::VectorXd x(3);
  x << -s[0] / 2, -s[1] / 2, std::sqrt(r2);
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

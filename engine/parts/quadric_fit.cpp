#include "engine/parts/quadric_fit.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "engine/core/scatter.h"
#include "engine/parts/least_squares.h"
#include "engine/parts/strided_sample.h"

namespace fclass {
namespace {

/// Stopping gain of the cylinder, sphere and ellipsoid refinements: an accepted step that
/// lowers the squared residual by less than this fraction ends the fit (the rms is then
/// within about 0.005% of where it would settle). The cone fit keeps the solver's 1e-6:
/// starting from a cylinder it creeps along its opening angle, and stopping it early
/// left real cones (a milk carton's rounded side) as worse spheres.
constexpr double kRefinementGain = 1e-4;

std::vector<Eigen::Vector3d> subsampleLike(const std::vector<Eigen::Vector3d>& v, size_t n_pts,
                                           int max_points) {
  if (v.size() != n_pts) return {};
  return stridedSample(v, max_points);
}

/// Points relative to an origin, one array per coordinate (m): the refinements' loops run
/// over plain arrays, which the compiler vectorizes, and write residuals and Jacobian
/// columns directly.
struct CoordinateArrays {
  std::vector<double> x, y, z;
};

CoordinateArrays relativeTo(const std::vector<Eigen::Vector3d>& pts,
                            const Eigen::Vector3d& origin) {
  CoordinateArrays c;
  c.x.resize(pts.size()), c.y.resize(pts.size()), c.z.resize(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) {
    c.x[i] = pts[i].x() - origin.x();
    c.y[i] = pts[i].y() - origin.y();
    c.z[i] = pts[i].z() - origin.z();
  }
  return c;
}

struct Pca {
  Eigen::Vector3d mean;
  Eigen::Matrix3d axes;      // columns, largest variance first
  Eigen::Vector3d variance;  // descending
};

Pca pca(const std::vector<Eigen::Vector3d>& pts) {
  Pca r;
  r.mean.setZero();
  for (const auto& p : pts) r.mean += p;
  r.mean /= static_cast<double>(std::max<size_t>(1, pts.size()));
  Scatter3 scatter;
  for (const auto& p : pts) scatter.add(p - r.mean);
  const Eigen::Matrix3d c = scatter.matrix() / static_cast<double>(std::max<size_t>(1, pts.size()));
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(c);
  for (int i = 0; i < 3; ++i) {
    r.axes.col(i) = es.eigenvectors().col(2 - i);
    r.variance[i] = std::max(0.0, es.eigenvalues()[2 - i]);
  }
  return r;
}

double largestExtent(const std::vector<Eigen::Vector3d>& pts) {
  if (pts.empty()) return 0;
  Eigen::Vector3d lo = pts[0], hi = pts[0];
  for (const auto& p : pts) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

double rmsOver(const QuadricFit& q, const std::vector<Eigen::Vector3d>& pts) {
  double s = 0;
  for (const auto& p : pts) {
    const double d = quadricDistance(q, p);
    s += d * d;
  }
  return std::sqrt(s / std::max<size_t>(1, pts.size()));
}

/// Two unit vectors completing `a` to a right-handed orthonormal frame.
void basisAround(const Eigen::Vector3d& a, Eigen::Vector3d& u, Eigen::Vector3d& v) {
  const Eigen::Vector3d t =
      std::abs(a.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  u = a.cross(t).normalized();
  v = a.cross(u).normalized();
}

/// The cross-product matrix of v: skew(v)·u = v × u.
Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d k;
  k << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return k;
}

/// The right Jacobian of SO(3) at the rotation vector w (rad): exp([w + δ]×) ≈
/// exp([w]×)·exp([J_r(w)·δ]×) for small δ.
Eigen::Matrix3d rightJacobianSO3(const Eigen::Vector3d& w) {
  const double t = w.norm();
  const Eigen::Matrix3d k = skew(w);
  if (t < 1e-6) return Eigen::Matrix3d::Identity() - k / 2 + k * k / 6;
  return Eigen::Matrix3d::Identity() - (1 - std::cos(t)) / (t * t) * k +
         (t - std::sin(t)) / (t * t * t) * k * k;
}

/// Kasa algebraic circle fit of 2D points; returns false when degenerate.
bool circle2d(const std::vector<Eigen::Vector2d>& q, Eigen::Vector2d& c, double& r) {
  if (q.size() < 3) return false;
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const auto& p : q) {
    const Eigen::Vector3d row(p.x(), p.y(), 1.0);
    A += row * row.transpose();
    b -= row * p.squaredNorm();
  }
  const Eigen::Vector3d s = A.ldlt().solve(b);
  if (!s.allFinite()) return false;
  c = Eigen::Vector2d(-s[0] / 2, -s[1] / 2);
  const double r2 = c.squaredNorm() - s[2];
  if (!(r2 > 0)) return false;
  r = std::sqrt(r2);
  return true;
}

bool sane(const QuadricFit& q, double extent, const QuadricFitOptions& o) {
  if (!q.center.allFinite() || !q.axis.allFinite() || !std::isfinite(q.residual_rms)) return false;
  const double lim = o.max_radius_factor * std::max(extent, 1e-6);
  switch (q.type) {
    case QuadricType::kCylinder:
    case QuadricType::kSphere:
      return q.radius > 0 && q.radius < lim;
    case QuadricType::kCone:
      return std::isfinite(q.radius) && std::abs(q.radius) < lim &&
             std::abs(q.half_angle) < 1.4;  // < ~80°: steeper is a plane
    case QuadricType::kEllipsoid:
      return q.semi_axes.allFinite() && q.semi_axes.minCoeff() > 0 && q.semi_axes.maxCoeff() < lim;
    case QuadricType::kPlane:
      return true;
    case QuadricType::kNone:
      break;
  }
  return false;
}

struct CylinderParams {
  Eigen::Vector3d a0, u0, v0, m;
  Eigen::Vector3d axis(const Eigen::VectorXd& x) const {
    return (a0 + x[0] * u0 + x[1] * v0).normalized();
  }
  Eigen::Vector3d point(const Eigen::VectorXd& x) const { return m + x[2] * u0 + x[3] * v0; }
};

QuadricFit cylinderFrom(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& axis0,
                        const Eigen::Vector3d& mean) {
  QuadricFit q;
  CylinderParams cp;
  cp.a0 = axis0.normalized();
  basisAround(cp.a0, cp.u0, cp.v0);
  cp.m = mean;
  std::vector<Eigen::Vector2d> proj;
  proj.reserve(pts.size());
  for (const auto& p : pts) proj.emplace_back((p - mean).dot(cp.u0), (p - mean).dot(cp.v0));
  Eigen::Vector2d c2;
  double r0;
  if (!circle2d(proj, c2, r0)) return q;
  Eigen::VectorXd x(5);
  x << 0, 0, c2.x(), c2.y(), r0;
  const int m = static_cast<int>(pts.size());
  const CoordinateArrays rel = relativeTo(pts, mean);
  // r_i = |d_i − (d_i·a)a| − R with d_i = p_i − c and a = w/|w|, w = a0 + x0·u0 + x1·v0:
  // ∂r/∂c = −e, ∂r/∂a = −(d·a)e with e the unit radial direction (e ⟂ a), ∂a/∂w = (I − aaᵀ)/|w|.
  auto evaluate = [&](const Eigen::VectorXd& xx, Eigen::VectorXd& r, Eigen::MatrixXd& J) {
    if (!(xx[4] > 0)) return false;
    const Eigen::Vector3d w = cp.a0 + xx[0] * cp.u0 + xx[1] * cp.v0;
    const double w_norm = w.norm();
    const Eigen::Vector3d a = w / w_norm, c = cp.point(xx) - mean;
    const double ax = a.x(), ay = a.y(), az = a.z(), cx = c.x(), cy = c.y(), cz = c.z();
    const double ux = cp.u0.x(), uy = cp.u0.y(), uz = cp.u0.z();
    const double vx = cp.v0.x(), vy = cp.v0.y(), vz = cp.v0.z();
    const double radius = xx[4];
    double* out = r.data();
    double* j0 = J.col(0).data();
    double* j1 = J.col(1).data();
    double* j2 = J.col(2).data();
    double* j3 = J.col(3).data();
    const double *x_of = rel.x.data(), *y_of = rel.y.data(), *z_of = rel.z.data();
#pragma GCC ivdep  // r, the columns of J and the coordinate arrays do not overlap
    for (int i = 0; i < m; ++i) {
      const double dx = x_of[i] - cx, dy = y_of[i] - cy, dz = z_of[i] - cz;
      const double h = dx * ax + dy * ay + dz * az;
      const double rx = dx - h * ax, ry = dy - h * ay, rz = dz - h * az;
      const double len = std::sqrt(rx * rx + ry * ry + rz * rz);
      out[i] = len - radius;
      // 1 / len, or 0 on the axis; written without a branch so that the loop vectorizes.
      const double on_axis = len <= 1e-15 ? 1.0 : 0.0;
      const double inv = (1 - on_axis) / (len + on_axis);
      const double eu = (rx * ux + ry * uy + rz * uz) * inv;
      const double ev = (rx * vx + ry * vy + rz * vz) * inv;
      j0[i] = -h * eu / w_norm;
      j1[i] = -h * ev / w_norm;
      j2[i] = -eu;
      j3[i] = -ev;
    }
    J.col(4).setConstant(-1);
    return true;
  };
  double rms;
  x = levenbergMarquardtJoint(evaluate, x, m, 40, &rms, kRefinementGain);
  q.type = QuadricType::kCylinder;
  q.axis = cp.axis(x);
  // Report the axis point at the points' mean height.
  const Eigen::Vector3d c = cp.point(x);
  q.center = c + (mean - c).dot(q.axis) * q.axis;
  q.radius = x[4];
  q.residual_rms = rms;
  return q;
}

}  // namespace

int quadricDof(QuadricType t) {
  switch (t) {
    case QuadricType::kPlane:
      return 3;
    case QuadricType::kSphere:
      return 4;
    case QuadricType::kCylinder:
      return 5;
    case QuadricType::kCone:
      return 6;
    case QuadricType::kEllipsoid:
      return 9;
    case QuadricType::kNone:
      break;
  }
  return 0;
}

double quadricDistance(const QuadricFit& q, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = p - q.center;
  switch (q.type) {
    case QuadricType::kPlane:
      return std::abs(d.dot(q.axis));
    case QuadricType::kSphere:
      return std::abs(d.norm() - q.radius);
    case QuadricType::kCylinder:
      return std::abs((d - d.dot(q.axis) * q.axis).norm() - q.radius);
    case QuadricType::kCone: {
      const double h = d.dot(q.axis);
      const double rho = (d - h * q.axis).norm();
      const double t = std::tan(q.half_angle);
      return std::abs(rho - (q.radius + h * t)) / std::sqrt(1 + t * t);
    }
    case QuadricType::kEllipsoid: {
      const Eigen::Vector3d l = q.rotation.transpose() * d;
      const double s = l.cwiseQuotient(q.semi_axes).norm();
      if (s < 1e-12) return q.semi_axes.minCoeff();
      return std::abs(l.norm() * (1 - 1 / s));
    }
    case QuadricType::kNone:
      break;
  }
  return INFINITY;
}

QuadricFit fitPlane(const std::vector<Eigen::Vector3d>& pts) {
  QuadricFit q;
  if (pts.size() < 3) return q;
  const Pca p = pca(pts);
  q.type = QuadricType::kPlane;
  q.center = p.mean;
  q.axis = p.axes.col(2);
  q.residual_rms = std::sqrt(p.variance[2]);
  return q;
}

QuadricFit fitSphere(const std::vector<Eigen::Vector3d>& all, const QuadricFitOptions& o) {
  QuadricFit q;
  if (all.size() < 4) return q;
  const std::vector<Eigen::Vector3d> pts = stridedSample(all, o.max_fit_points);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  // Algebraic: |p|² + D·p + E = 0 (centred for conditioning).
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  Eigen::Vector4d b = Eigen::Vector4d::Zero();
  for (const auto& p0 : pts) {
    const Eigen::Vector3d p = p0 - mean;
    const Eigen::Vector4d row(p.x(), p.y(), p.z(), 1.0);
    A += row * row.transpose();
    b -= row * p.squaredNorm();
  }
  const Eigen::Vector4d s = A.ldlt().solve(b);
  if (!s.allFinite()) return q;
  Eigen::Vector3d c = -s.head<3>() / 2;
  const double r2 = c.squaredNorm() - s[3];
  if (!(r2 > 0)) return q;
  Eigen::VectorXd x(4);
  x << c.x(), c.y(), c.z(), std::sqrt(r2);
  const int m = static_cast<int>(pts.size());
  const CoordinateArrays rel = relativeTo(pts, mean);
  // r_i = |p_i − mean − c| − R: ∂r/∂c = −(unit direction from the centre), ∂r/∂R = −1.
  auto evaluate = [&](const Eigen::VectorXd& xx, Eigen::VectorXd& r, Eigen::MatrixXd& J) {
    if (!(xx[3] > 0)) return false;
    const double cx = xx[0], cy = xx[1], cz = xx[2], radius = xx[3];
    double* out = r.data();
    double* j0 = J.col(0).data();
    double* j1 = J.col(1).data();
    double* j2 = J.col(2).data();
    for (int i = 0; i < m; ++i) {
      const double dx = rel.x[i] - cx, dy = rel.y[i] - cy, dz = rel.z[i] - cz;
      const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
      out[i] = len - radius;
      const bool away = len > 1e-15;  // on the centre: no direction
      j0[i] = away ? -(dx / len) : -0.0;
      j1[i] = away ? -(dy / len) : -0.0;
      j2[i] = away ? -(dz / len) : -0.0;
    }
    J.col(3).setConstant(-1);
    return true;
  };
  x = levenbergMarquardtJoint(evaluate, x, m, 30, nullptr, kRefinementGain);
  q.type = QuadricType::kSphere;
  q.center = mean + x.head<3>();
  q.radius = x[3];
  q.axis = Eigen::Vector3d::UnitZ();
  q.residual_rms = rmsOver(q, all);
  return q;
}

QuadricFit fitCylinder(const std::vector<Eigen::Vector3d>& all,
                       const std::vector<Eigen::Vector3d>& all_normals,
                       const QuadricFitOptions& o) {
  QuadricFit best;
  if (all.size() < 6) return best;
  const std::vector<Eigen::Vector3d> pts = stridedSample(all, o.max_fit_points);
  const std::vector<Eigen::Vector3d> normals =
      subsampleLike(all_normals, all.size(), o.max_fit_points);
  const Pca p = pca(pts);
  std::vector<Eigen::Vector3d> candidates = {p.axes.col(0), p.axes.col(1), p.axes.col(2)};
  if (!normals.empty()) {
    Scatter3 nn;
    for (const auto& n : normals)
      if (n.allFinite()) nn.add(n);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(nn.matrix());
    candidates.insert(candidates.begin(), es.eigenvectors().col(0));
  }
  if (o.cylinder_starts >= 1 && static_cast<size_t>(o.cylinder_starts) < candidates.size())
    candidates.resize(static_cast<size_t>(o.cylinder_starts));
  const double extent = largestExtent(pts);
  for (const Eigen::Vector3d& a : candidates) {
    QuadricFit q = cylinderFrom(pts, a, p.mean);
    if (q.type == QuadricType::kNone || !sane(q, extent, o)) continue;
    if (best.type == QuadricType::kNone || q.residual_rms < best.residual_rms) best = q;
  }
  if (best.type != QuadricType::kNone) best.residual_rms = rmsOver(best, all);
  return best;
}

QuadricFit fitCone(const std::vector<Eigen::Vector3d>& all,
                   const std::vector<Eigen::Vector3d>& normals, const QuadricFitOptions& o) {
  if (all.size() < 7) return {};
  return fitConeFrom(all, fitCylinder(all, normals, o), o);
}

QuadricFit fitConeFrom(const std::vector<Eigen::Vector3d>& all, const QuadricFit& cyl,
                       const QuadricFitOptions& o) {
  QuadricFit q;
  if (all.size() < 7 || cyl.type != QuadricType::kCylinder) return q;
  const std::vector<Eigen::Vector3d> pts = stridedSample(all, o.max_fit_points);
  CylinderParams cp;
  cp.a0 = cyl.axis;
  basisAround(cp.a0, cp.u0, cp.v0);
  cp.m = cyl.center;
  Eigen::VectorXd x(6);
  x << 0, 0, 0, 0, cyl.radius, 0;
  const int m = static_cast<int>(pts.size());
  auto res = [&](const Eigen::VectorXd& xx, Eigen::VectorXd& r) {
    const Eigen::Vector3d a = cp.axis(xx), c = cp.point(xx);
    const double norm = std::sqrt(1 + xx[5] * xx[5]);
    for (int i = 0; i < m; ++i) {
      const Eigen::Vector3d d = pts[i] - c;
      const double h = d.dot(a);
      r[i] = ((d - h * a).norm() - (xx[4] + h * xx[5])) / norm;
    }
    return true;
  };
  // r_i = (ρ_i − (R + h_i·t)) / √(1 + t²), ρ_i = |d_i − h_i a|, h_i = d_i·a, d_i = p_i − c,
  // with e_i the unit radial direction (e ⟂ a) and a = w/|w|:
  // ∂r/∂c = (−e + t·a)/N, ∂r/∂w = −(h + t·ρ)(I − aaᵀ)e/(|w|·N) = −(h + t·ρ)e/(|w|·N),
  // ∂r/∂R = −1/N, ∂r/∂t = −h/N − r·t/N², where N = √(1 + t²).
  auto jac = [&](const Eigen::VectorXd& xx, Eigen::MatrixXd& J) {
    const Eigen::Vector3d w = cp.a0 + xx[0] * cp.u0 + xx[1] * cp.v0;
    const double w_norm = w.norm();
    const Eigen::Vector3d a = w / w_norm, c = cp.point(xx);
    const double t = xx[5], norm = std::sqrt(1 + t * t);
    const double au = a.dot(cp.u0), av = a.dot(cp.v0);
    for (int i = 0; i < m; ++i) {
      const Eigen::Vector3d d = pts[i] - c;
      const double h = d.dot(a);
      const Eigen::Vector3d radial = d - h * a;
      const double rho = radial.norm();
      const Eigen::Vector3d e =
          rho > 1e-15 ? Eigen::Vector3d(radial / rho) : Eigen::Vector3d::Zero();
      const double eu = e.dot(cp.u0), ev = e.dot(cp.v0);
      const double r = (rho - (xx[4] + h * t)) / norm;
      const double tilt = -(h + t * rho) / (w_norm * norm);
      J(i, 0) = tilt * eu;
      J(i, 1) = tilt * ev;
      J(i, 2) = (-eu + t * au) / norm;
      J(i, 3) = (-ev + t * av) / norm;
      J(i, 4) = -1 / norm;
      J(i, 5) = -h / norm - r * t / (norm * norm);
    }
  };
  x = levenbergMarquardtAnalytic(res, jac, x, m, 40);
  q.type = QuadricType::kCone;
  q.axis = cp.axis(x);
  q.center = cp.point(x);
  q.radius = x[4];
  q.half_angle = std::atan(x[5]);
  q.residual_rms = rmsOver(q, all);
  if (!sane(q, largestExtent(pts), o) || q.radius <= 0) q.type = QuadricType::kNone;
  return q;
}

QuadricFit fitEllipsoid(const std::vector<Eigen::Vector3d>& all, const QuadricFitOptions& o) {
  if (all.size() < 10) return {};
  return fitEllipsoidFrom(all, fitSphere(all, o), o);
}

QuadricFit fitEllipsoidFrom(const std::vector<Eigen::Vector3d>& all, const QuadricFit& sph,
                            const QuadricFitOptions& o) {
  QuadricFit q;
  if (all.size() < 10) return q;
  const std::vector<Eigen::Vector3d> pts = stridedSample(all, o.max_fit_points);
  const Pca p = pca(pts);
  const double extent = largestExtent(pts);
  const Eigen::Vector3d c0 =
      sph.type == QuadricType::kSphere && sane(sph, extent, o) ? sph.center : p.mean;
  const double r0 =
      sph.type == QuadricType::kSphere && sane(sph, extent, o) ? sph.radius : extent / 2;
  const Eigen::Matrix3d R0 = p.axes;
  Eigen::VectorXd x(9);
  x << 0, 0, 0, 0, 0, 0, std::log(r0), std::log(r0), std::log(r0);
  const int m = static_cast<int>(pts.size());
  auto rotation = [&](const Eigen::VectorXd& xx) {
    const Eigen::Vector3d w = xx.head<3>();
    const double ang = w.norm();
    const Eigen::Matrix3d dR = ang < 1e-12 ? Eigen::Matrix3d::Identity()
                                           : Eigen::AngleAxisd(ang, w / ang).toRotationMatrix();
    return Eigen::Matrix3d(R0 * dR);
  };
  auto res = [&](const Eigen::VectorXd& xx, Eigen::VectorXd& r) {
    if (xx.tail<3>().maxCoeff() > 5 || xx.tail<3>().minCoeff() < -12) return false;
    const Eigen::Matrix3d R = rotation(xx);
    const Eigen::Vector3d ax = xx.tail<3>().array().exp();
    const Eigen::Vector3d c = c0 + xx.segment<3>(3);
    for (int i = 0; i < m; ++i) {
      const Eigen::Vector3d l = R.transpose() * (pts[i] - c);
      const double s = l.cwiseQuotient(ax).norm();
      r[i] = s < 1e-12 ? ax.minCoeff() : l.norm() * (1 - 1 / s);
    }
    return true;
  };
  // r_i = |l|(1 − 1/s), l = Rᵀ(p_i − c), s = |l ⊘ ax|, R = R0·exp([w]×), ax = exp(η):
  // ∂r/∂l = (1 − 1/s)·l/|l| + |l|/s²·∂s/∂l with ∂s/∂l_k = l_k/(ax_k²·s); ∂l/∂c = −Rᵀ;
  // ∂l/∂w = [l]×·J_r(w) (J_r: the right Jacobian of SO(3)); ∂s/∂η_k = −(l_k/ax_k)²/s.
  auto jac = [&](const Eigen::VectorXd& xx, Eigen::MatrixXd& J) {
    const Eigen::Matrix3d R = rotation(xx);
    const Eigen::Vector3d ax = xx.tail<3>().array().exp();
    const Eigen::Vector3d c = c0 + xx.segment<3>(3);
    const Eigen::Matrix3d Jr = rightJacobianSO3(xx.head<3>());
    for (int i = 0; i < m; ++i) {
      const Eigen::Vector3d l = R.transpose() * (pts[i] - c);
      const Eigen::Vector3d scaled = l.cwiseQuotient(ax);
      const double len = l.norm(), s = scaled.norm();
      if (s < 1e-12 || len < 1e-15) {  // at the centre: the residual is a constant there
        J.row(i).setZero();
        continue;
      }
      const double dr_ds = len / (s * s);
      const Eigen::Vector3d dr_dl = (1 - 1 / s) / len * l + dr_ds / s * scaled.cwiseQuotient(ax);
      J.block<1, 3>(i, 0) = dr_dl.cross(l).transpose() * Jr;  // dr_dlᵀ·[l]× = (dr_dl × l)ᵀ
      J.block<1, 3>(i, 3) = -(R * dr_dl).transpose();
      J.block<1, 3>(i, 6) = (-dr_ds / s) * scaled.cwiseProduct(scaled).transpose();
    }
  };
  x = levenbergMarquardtAnalytic(res, jac, x, m, 40, nullptr, kRefinementGain);
  q.type = QuadricType::kEllipsoid;
  q.rotation = rotation(x);
  q.semi_axes = x.tail<3>().array().exp();
  q.center = c0 + x.segment<3>(3);
  Eigen::Index imax;
  q.semi_axes.maxCoeff(&imax);
  q.axis = q.rotation.col(imax);
  q.radius = q.semi_axes.maxCoeff();
  q.residual_rms = rmsOver(q, all);
  if (!sane(q, extent, o)) q.type = QuadricType::kNone;
  return q;
}

namespace {

/// The fit's score, or NaN when it is left out (no fit, or degenerate).
double scoreOf(const QuadricFit& q, double extent, const QuadricFitOptions& o) {
  if (q.type == QuadricType::kNone || !sane(q, extent, o)) return NAN;
  return std::max(q.residual_rms, o.noise_floor) *
         (1 + o.complexity_penalty * (quadricDof(q.type) - 3));
}

/// The lowest score a fit of type `t` can have (its residual at the noise floor).
double scoreFloor(QuadricType t, const QuadricFitOptions& o) {
  return o.noise_floor * (1 + o.complexity_penalty * (quadricDof(t) - 3));
}

}  // namespace

std::vector<QuadricFit> fitQuadrics(const std::vector<Eigen::Vector3d>& pts,
                                    const std::vector<Eigen::Vector3d>& normals,
                                    const QuadricFitOptions& o) {
  // The cone starts from the cylinder and the ellipsoid from the sphere: each is fitted once.
  const QuadricFit sphere = fitSphere(pts, o);
  const QuadricFit cylinder = fitCylinder(pts, normals, o);
  std::vector<QuadricFit> fits = {fitPlane(pts), sphere, cylinder, fitConeFrom(pts, cylinder, o),
                                  fitEllipsoidFrom(pts, sphere, o)};
  const double extent = largestExtent(pts);
  std::vector<QuadricFit> out;
  for (QuadricFit& q : fits) {
    q.score = scoreOf(q, extent, o);
    if (!std::isnan(q.score)) out.push_back(q);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const QuadricFit& a, const QuadricFit& b) { return a.score < b.score; });
  return out;
}

QuadricFit fitBestQuadric(const std::vector<Eigen::Vector3d>& pts,
                          const std::vector<Eigen::Vector3d>& normals, const QuadricFitOptions& o) {
  // fitQuadrics' first entry without fitting what cannot be it: the models in order of
  // their score floors (plane, sphere, cylinder, cone, ellipsoid, as fitQuadrics lists
  // them), stopping once the best so far scores no more than the next model's floor (an
  // equal score loses to the earlier model there too).
  const double extent = largestExtent(pts);
  QuadricFit best;
  best.score = INFINITY;
  auto consider = [&](QuadricFit q) {
    q.score = scoreOf(q, extent, o);
    if (q.score < best.score) best = q;
  };
  auto worthFitting = [&](QuadricType t) { return best.score > scoreFloor(t, o); };
  consider(fitPlane(pts));
  if (worthFitting(QuadricType::kSphere)) {
    const QuadricFit sphere = fitSphere(pts, o);
    consider(sphere);
    if (worthFitting(QuadricType::kCylinder)) {
      const QuadricFit cylinder = fitCylinder(pts, normals, o);
      consider(cylinder);
      if (worthFitting(QuadricType::kCone)) consider(fitConeFrom(pts, cylinder, o));
      if (worthFitting(QuadricType::kEllipsoid)) consider(fitEllipsoidFrom(pts, sphere, o));
    }
  }
  return std::isfinite(best.score) ? best : QuadricFit{};
}

}  // namespace fclass

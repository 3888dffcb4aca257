#include "engine/lowlevel/point_spread.h"

#include <Eigen/Eigenvalues>

namespace fclass {

PointSpread pointSpread(const Scan& scan, const std::vector<int>& idx) {
  PointSpread out;
  if (idx.empty()) return out;
  for (int i : idx) out.mean += scan.points[i].cast<double>();
  out.mean /= static_cast<double>(idx.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int i : idx) {
    const Eigen::Vector3d d = scan.points[i].cast<double>() - out.mean;
    cov += d * d.transpose();
  }
  cov /= static_cast<double>(idx.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  out.axes = es.eigenvectors();
  out.variances = es.eigenvalues();
  return out;
}

}  // namespace fclass

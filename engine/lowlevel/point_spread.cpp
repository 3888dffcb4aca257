#include "engine/lowlevel/point_spread.h"

#include <Eigen/Eigenvalues>

#include "engine/core/scatter.h"

namespace fclass {

PointSpread pointSpread(const Scan& scan, const std::vector<int>& idx) {
  PointSpread out;
  if (idx.empty()) return out;
  Sum3 sum;
  for (int i : idx) sum.add(scan.points[i].cast<double>());
  out.mean = sum.value() / static_cast<double>(idx.size());
  Scatter3 scatter;
  for (int i : idx) scatter.add(scan.points[i].cast<double>() - out.mean);
  const Eigen::Matrix3d cov = scatter.matrix() / static_cast<double>(idx.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  out.axes = es.eigenvectors();
  out.variances = es.eigenvalues();
  return out;
}

}  // namespace fclass

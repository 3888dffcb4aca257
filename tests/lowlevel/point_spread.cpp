#include "engine/lowlevel/point_spread.h"

#include <catch2/catch.hpp>
#include <cmath>

TEST_CASE("pointSpread: mean, axes by increasing variance, variances in m²", "[lowlevel]") {
  // A 0.4 × 0.1 m grid of points in the plane z = 1, long side along x + y.
  fclass::Scan scan;
  const Eigen::Vector3d along = Eigen::Vector3d(1, 1, 0).normalized();
  const Eigen::Vector3d across = Eigen::Vector3d(-1, 1, 0).normalized();
  std::vector<int> idx;
  for (int a = 0; a <= 40; ++a)
    for (int b = 0; b <= 10; ++b) {
      const Eigen::Vector3d p =
          Eigen::Vector3d(0.5, 0.2, 1) + (a * 0.01 - 0.2) * along + (b * 0.01 - 0.05) * across;
      idx.push_back(static_cast<int>(scan.points.size()));
      scan.points.push_back(p.cast<float>());
    }
  scan.width = static_cast<int>(scan.points.size());
  scan.height = 1;
  const fclass::PointSpread s = fclass::pointSpread(scan, idx);
  CHECK(s.mean.isApprox(Eigen::Vector3d(0.5, 0.2, 1), 1e-6));
  CHECK(std::abs(s.axes.col(2).dot(along)) == Approx(1).margin(1e-9));
  CHECK(std::abs(s.axes.col(1).dot(across)) == Approx(1).margin(1e-9));
  CHECK(std::abs(s.axes.col(0).z()) == Approx(1).margin(1e-9));
  // Variance of 41 evenly spaced values over [-0.2, 0.2]: (0.01² · (41² − 1) / 12).
  CHECK(s.variances(2) == Approx(1e-4 * (41 * 41 - 1) / 12.0).epsilon(1e-4));
  CHECK(s.variances(0) == Approx(0).margin(1e-12));
  const fclass::PointSpread none = fclass::pointSpread(scan, {});
  CHECK(none.mean.isZero());
  CHECK(none.axes.isIdentity());
}

// The principal axes of a set of scan points, shared by the low-level steps that judge a
// region's or a piece's shape from its spread.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/io/scan.h"

namespace fclass {

/// Mean and principal axes of scan points (sensor frame, m).
struct PointSpread {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();  ///< m, sensor frame
  /// Unit principal axes as columns, by increasing variance: col(2) is the longest.
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d variances = Eigen::Vector3d::Zero();  ///< m², along each axis
};

/// The spread of scan.points[i] for i in `idx` (empty idx: mean 0, identity axes).
PointSpread pointSpread(const Scan& scan, const std::vector<int>& idx);

}  // namespace fclass

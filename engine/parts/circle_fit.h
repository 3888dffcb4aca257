// Fitting a circle in 3D (an aperture rim) to points.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace fclass {

struct Circle3d {
  bool valid = false;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();   ///< m
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< unit, normal of the circle's plane
  double radius = 0;                                  ///< m
  double rms = 0;  ///< m, rms in-plane distance of the points to the circle
};

/// Circle in the plane through the points' mean with unit normal `normal` (the points are
/// projected onto it): algebraic fit refined geometrically. Works on arcs. ≥ 3 points.
Circle3d fitCircleWithNormal(const std::vector<Eigen::Vector3d>& pts,
                             const Eigen::Vector3d& normal);

/// The algebraic (Kasa) circle alone, in that plane: it minimizes the squared differences
/// of squared distances, which keeps the centre inside an oval's outline where the
/// geometric refinement above may settle on a large circle through its flatter side.
/// `rms` is the points' rms distance to it. ≥ 3 points.
Circle3d fitCircleAlgebraic(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& normal);

/// As above, with the plane's normal from the points' least-squares plane.
Circle3d fitCircle(const std::vector<Eigen::Vector3d>& pts);

}  // namespace fclass

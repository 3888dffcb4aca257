// The stability of a support (paper 4.3.1): two tests on the ground projection.
//
// 1. The centre of the supported part lies inside the polygon of the connection points
//    of the support to the part (one connection point: within a distance of the centre).
// 2. A large enough fraction of the supported part's ground projection lies inside the
//    polygon of the whole support (its footprint).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/parts/segmented_scan.h"

namespace fclass {

struct StabilityResult {
  bool stable = false;
  bool centre_inside = false;
  /// m: how far the centre lies inside the connection polygon (negative: outside); for a
  /// single connection point, minus its distance to the centre.
  double centre_margin = 0;
  double support_fraction = 0;  ///< fraction of the projection inside the footprint
  double connection_area = 0;   ///< m², area of the connection polygon
  std::string reason;           ///< why it is unstable
};

/// `connections`: the support's connection points to the supported part (xy, m).
/// `footprint`: points of the whole support (xy, m; the connections are added).
/// `centre`: the supported part's centre (xy). `projection`: samples of the supported
/// part's ground projection. `max_centre_offset` (m): a single connection point must be
/// this close to the centre. `min_support_fraction`: test 2's bound.
StabilityResult assessStability(const std::vector<Eigen::Vector2d>& connections,
                                const std::vector<Eigen::Vector2d>& footprint,
                                const Eigen::Vector2d& centre,
                                const std::vector<Eigen::Vector2d>& projection,
                                double max_centre_offset, double min_support_fraction);

/// Where a support meets the part it holds and what it stands on, in ground projection.
struct SupportGeometry {
  /// Connection points (xy, m): each straight stick's upper end; for plates and bent
  /// (deformed) sticks, the convex hull of their points within kTopBand of their top.
  std::vector<Eigen::Vector2d> connections;
  std::vector<Eigen::Vector3d> tops;  ///< the same points in 3-D (m)
  /// The whole support's projection (xy, m): straight stick ends and the hull of the
  /// other parts' points.
  std::vector<Eigen::Vector2d> footprint;
};

/// Height band (m) under a plate's top whose points are its connection points.
inline constexpr double kTopBand = 0.02;

SupportGeometry supportGeometry(const SegmentedScan& scan, const std::vector<int>& support);

}  // namespace fclass

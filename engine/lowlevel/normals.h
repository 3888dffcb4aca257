// Surface normals and surface variation per point.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/io/scan.h"
#include "engine/lowlevel/low_level_options.h"
#include "engine/lowlevel/neighbourhood.h"

namespace fclass {

struct NormalField {
  /// Per scan point: unit normal oriented toward the sensor origin (sensor frame), NaN
  /// where not computed (outside the mask, holes, too few neighbours).
  std::vector<Eigen::Vector3f> normals;
  /// Per scan point: surface variation λ0 / (λ0 + λ1 + λ2) of the neighbourhood
  /// covariance (0 on a plane, up to 1/3); NaN where no normal.
  std::vector<float> curvature;
};

/// Angular spacing (rad) between the rays of horizontally adjacent valid pixels of an
/// organized scan (median over a subsample); 0 when it cannot be measured.
double angularPitch(const Scan& scan);

/// Estimates normals for the points with mask[i] != 0 by PCA of their neighbourhood
/// (the neighbours may lie outside the mask).
///
/// Organized scans: a square window whose radius (px) is normal_radius / (range ·
/// pitch), clamped to [normal_min_window, normal_max_window]. Window sums of the 10
/// moments come from integral images over the valid pixels, so holes just drop out;
/// windows containing a depth jump (see markJumpEdges) are summed explicitly instead,
/// over the pixels reachable from p inside the window through 4-neighbour links
/// without a depth jump, so that normals do not bleed across occlusions.
/// Unorganized scans: the normal_k nearest neighbours.
NormalField estimateNormals(const Scan& scan, const std::vector<float>& ranges,
                            const std::vector<char>& mask, const Neighbourhood& neighbours,
                            const LowLevelOptions& options);

}  // namespace fclass

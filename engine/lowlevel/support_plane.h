// The support plane (floor or a board) under the object, and the up vector.
#pragma once

#include <vector>

#include "engine/io/scan.h"
#include "engine/lowlevel/low_level_options.h"
#include "engine/lowlevel/low_level_result.h"

namespace fclass {

/// Half-width (m) of the plane's inlier band at `range` (m from the sensor).
double planeBand(const LowLevelOptions& options, double range);

/// The fixed subsample of valid points (evenly spread in index order, at most
/// ransac_sample_points) on which findSupportPlane scores hypotheses.
std::vector<int> planeSample(const Scan& scan, const LowLevelOptions& options);

/// Finds the support plane by sequential RANSAC on the valid points (deterministic:
/// fixed seed, fixed subsample), each candidate refined by least squares on all its
/// inliers. A point supports a plane when it lies within planeBand of it and (when
/// `normals` is given, one per scan point, NaN = unknown) its normal is within
/// plane_normal_tolerance_deg of the plane's. Hypotheses are scored on a fixed
/// subsample of ransac_sample_points valid points, evenly spread in index order: only
/// their normals are needed. Among up to `max_planes` candidates, the support plane is
/// the one with the most supporting subsample points that (1) has at least
/// `min_plane_fraction` of the subsample, (2)
/// oriented toward the sensor, is within `max_tilt_from_expected_deg` of
/// `expected_up` (or within `given_up_tolerance_deg` of a given `up`, oriented along
/// it), (3) has at least `min_cluster_points` points above it and (4) at most
/// `max_below_fraction` of the off-plane points below it (an opaque support hides what
/// is under it) or no more points below it than `max_below_to_above` times the points
/// above it (the top of a box with another object stacked on it).
/// SupportPlane::inliers are all points within the band, whatever their normals. When no candidate
/// qualifies, the ground is a synthetic plane normal to the given `up` (source = kGiven) or to
/// `expected_up` (source = kAssumed) through the `synthetic_ground_percentile` lowest points along
/// it, with found = false.
///
/// `ranges`: pointRanges(scan). All quantities in the sensor frame, metres.
SupportPlane findSupportPlane(const Scan& scan, const std::vector<float>& ranges,
                              const std::vector<Eigen::Vector3f>* normals,
                              const LowLevelOptions& options);

}  // namespace fclass

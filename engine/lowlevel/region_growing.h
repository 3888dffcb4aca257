// Region growing into an over-segmentation (the first steps of the UE algorithm the
// paper follows: edges first, then smooth regions between them).
#pragma once

#include <cstdint>
#include <vector>

#include "engine/io/scan.h"
#include "engine/lowlevel/low_level_options.h"
#include "engine/lowlevel/low_level_result.h"
#include "engine/lowlevel/neighbourhood.h"
#include "engine/lowlevel/normals.h"

namespace fclass {

/// Grows regions over the points with cluster_of[i] ≥ 0 and fills `region_of`.
///
/// 1. Cores: from seeds in index order, flood-fill over direct-neighbour links between
///    edge-free points (no kJumpEdge / kCreaseEdge) of the same cluster with no depth
///    jump and normals within smooth_angle_deg.
/// 2. Cores smaller than min_region_points are dissolved.
/// 3. The remaining points (edge bands, dissolved cores) join the nearest core by a
///    breadth-first dilation over depth-continuous links within their cluster, so a
///    crease band splits down its middle and no region crosses a jump. A point joins
///    only within twice its normal window radius (px hops, NormalField::window) of a
///    core: a crease band is narrower, and a thin part that is edge band all over (every
///    window spans its own sides) must not be swallowed by the surface it stands on.
/// 4. What no core reaches (islands behind jumps, thin parts) is grown the same way
///    ignoring the edge flags, with normals within crease_angle_deg instead of
///    smooth_angle_deg: on a thin part every window spans its sides, the normals are
///    smeared and noisy, and only a fold as steep as a crease may stop growth (else the
///    part crumbles into specks that the next step floods from the surface it stands
///    on). Islands smaller than min_region_points are dissolved and filled from their
///    neighbours by an unbounded dilation, the rest stay -1.
/// 5. Regions made of straight sticks meeting at an angle are cut into the sticks
///    (splitStickRegions, stick_splitting.h).
/// 6. With `up` (the support plane's normal, sensor frame; nullptr when no plane was
///    found), a level face is cut from the pieces of its region hanging below it
///    (splitLevelFaces, level_face_splitting.h).
///
/// Regions are ordered by cluster, then by first point index; their statistics
/// (centroid, mean normal, curvature, range, edge counts) are filled in.
std::vector<Region> growRegions(const Scan& scan, const std::vector<float>& ranges,
                                const NormalField& field, const std::vector<std::uint8_t>& flags,
                                const std::vector<int>& cluster_of, const Neighbourhood& neighbours,
                                const LowLevelOptions& options, const Eigen::Vector3f* up,
                                std::vector<int>* region_of);

}  // namespace fclass

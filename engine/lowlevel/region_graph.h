// The region connectivity graph (paper section 4.1): every pair of adjacent regions
// classified connected, occluded or disconnected from the depths along their boundary.
#pragma once

#include <vector>

#include "engine/io/scan.h"
#include "engine/lowlevel/low_level_options.h"
#include "engine/lowlevel/low_level_result.h"
#include "engine/lowlevel/neighbourhood.h"

namespace fclass {

/// Builds the graph over the regions of `region_of` (per point region id or -1).
///
/// Links: pairs of points of two different regions within graph_window pixels of each
/// other (any pixels in between may be holes or unlabelled) on grids, k-NN pairs
/// otherwise. Each link is depth-continuous (no jump, see isDepthJump with the pixel
/// steps) or a jump with a nearer side. Pairs with fewer than min_boundary_links links
/// are not adjacent. A pair is kConnected when at least connected_fraction of its
/// links are continuous; otherwise kOccluded when at least occlusion_consistency of
/// the jump links have the same nearer region (the occluder); otherwise kDisconnected
/// (a gap whose sides do not consistently pass one behind the other).
/// boundary_length counts the points of either region with a link to the other.
/// The result is sorted by (a, b).
std::vector<RegionAdjacency> buildRegionGraph(const Scan& scan, const std::vector<float>& ranges,
                                              const std::vector<int>& region_of,
                                              const Neighbourhood& neighbours,
                                              const LowLevelOptions& options);

}  // namespace fclass

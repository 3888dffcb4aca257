// Coarser processing of a scan: every stride-th row and column of its grid.
#pragma once

#include "engine/io/scan.h"

namespace fclass {

/// The scan seen through a coarser grid. Organized: pixel (v, u) of the result is pixel
/// (stride·v, stride·u) of `scan` (width and height ⌈W/stride⌉ × ⌈H/stride⌉), so the
/// result is still a projective grid, of focal length f/stride. Unorganized: every
/// stride²-th point from the first, the same reduction. Points (metres, sensor frame),
/// holes, labels, sensor origin and source are kept as they are, and the result's
/// `stride` is scan.stride · stride; stride 1 returns a copy. `stride` must be at least 1.
Scan strideScan(const Scan& scan, int stride);

}  // namespace fclass

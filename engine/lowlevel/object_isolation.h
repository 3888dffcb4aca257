// Isolating the object: Euclidean clusters of the points above the support plane.
#pragma once

#include <vector>

#include "engine/io/scan.h"
#include "engine/lowlevel/low_level_options.h"
#include "engine/lowlevel/low_level_result.h"
#include "engine/lowlevel/neighbourhood.h"

namespace fclass {

struct Isolation {
  /// Clusters with ≥ min_cluster_points points, largest first (ties: lowest first
  /// index); clusters[0] is the object. Empty when nothing stands above the plane.
  std::vector<Cluster> clusters;
  std::vector<int> cluster_of;  ///< per scan point: index in `clusters` or -1
  /// Plane-level points given back to the objects (organized scans): grid components
  /// of points within the plane band, inside the bounding box of the above-plane
  /// points, whose boundary is at least enclosed_ground_fraction above-plane points,
  /// at least enclosed_continuous_fraction of them without a depth jump — the inside
  /// bottom of a container (not the floor seen through a frame). Ascending.
  std::vector<int> recovered;
  /// Band points given back to a low object they continue (organized scans; see
  /// LowLevelOptions::attached_min_sigmas): grown from the kept points through grid
  /// neighbours without a depth jump, each higher above the plane than
  /// attached_min_sigmas deviations of the floor's height noise beside the object.
  /// Ascending; also in `recovered`.
  std::vector<int> attached;
};

/// Keeps the valid points higher than planeBand(range) + min_height_above_plane above
/// `ground` (all valid points when !ground.found), links neighbours (grid window of
/// radius cluster_window, or the k-NN graph) closer than
/// depthThreshold(cluster_tolerance_*)·steps in 3D (k-NN graphs: at least 2.5× the
/// median point spacing), and returns the connected components.
Isolation isolateObjects(const Scan& scan, const std::vector<float>& ranges,
                         const SupportPlane& ground, const Neighbourhood& neighbours,
                         const LowLevelOptions& options);

}  // namespace fclass

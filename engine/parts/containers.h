// Containers (paper section 4.2): concavities found as a convex (outer) and a concave
// (inner) deformed surface in an occlusion relation (or connected through the rim) (the inner one
// may be a crescent that the elongation test calls a bent stick), or as a single upright
// cylindrical part, with the aperture curve (a circle: centre, normal, radius) fitted to the rim.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/parts/primitive_part.h"
#include "engine/parts/space_oracle.h"

namespace fclass {

struct ContainerOptions {
  /// Rim band: points within max(rim_band_min, rim_band · height) of the top (along the
  /// axis) form the aperture curve. m / fraction.
  double rim_band = 0.08;
  double rim_band_min = 0.004;
  /// Outer and inner plates must be closer than this (m).
  double max_gap = 0.03;
  /// The outer surface must fit a cylinder, cone, sphere or ellipsoid, and the inner
  /// plate's points must lie within this factor of its radius from the axis (or centre).
  double inner_radius_factor = 1.15;
  /// Both surfaces reach the rim: their highest points along the axis differ by at most
  /// this fraction of the container's height (or rim_band_min).
  double rim_top_tolerance = 0.15;
  /// The inner surface's largest extent is at least this fraction of the outer's.
  double min_inner_extent_ratio = 0.3;
  /// Evidence of an opening (the inner surface is seen *through* an aperture, not a closed
  /// lid or an upturned base): either the inner surface is a wall, its points at least
  /// this ratio of the 95th-percentile radius from the axis at their 10th percentile (a
  /// uniformly seen disc gives sqrt(0.1/0.95) = 0.32; a wall seen through the rim ~0.7-1),
  /// or it reaches down at least this fraction of the container's height (a base recessed
  /// inside its foot ring or a domed lid stays within ~1 cm, a tenth of a cup's height).
  double opening_min_wall_ratio = 0.6;
  double opening_min_depth_fraction = 0.5;
  /// Single cylindrical parts are containers only when their axis is within this angle
  /// of the up direction (deg): an opening is looked for at the upper end.
  double single_max_tilt_deg = 35;
  /// ... and only when they are a tube rather than a sliver of one: their points cover at
  /// least this arc around the axis (deg, in 10° bins) and span this many radii along it.
  double single_min_arc_deg = 100;
  double single_min_height_radii = 1.0;
  /// Single cylindrical parts: the aperture is found (open top) when at least this
  /// fraction of the samples of a disc (0.7 · radius) just below the rim is free space
  /// (the sensor saw into the part through its top).
  double open_free_fraction = 0.4;
  double disc_step = 0.004;  ///< m, sample spacing of the disc test
};

/// Containers over `parts` (object frame; `relations` sorted by (a, b)). `oracle`
/// (optional) decides whether single cylindrical parts are open; without it their
/// aperture is not found. Each part is in at most one container.
std::vector<Container> findContainers(const std::vector<PrimitivePart>& parts,
                                      const std::vector<PartRelation>& relations,
                                      const std::vector<Eigen::Vector3d>& points,
                                      const SpaceOracle* oracle,
                                      const ContainerOptions& options = {});

}  // namespace fclass

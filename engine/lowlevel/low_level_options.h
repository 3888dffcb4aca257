// Parameters of the low level (support plane, isolation, normals, edges, regions,
// region graph), with their defaults and a validity check.
//
// Lengths in metres, angles in degrees (as in the YAML files), "range" = distance of a
// point from the scan's sensor origin. Depth-relative thresholds follow the noise of
// triangulating sensors (σ ∝ range²): threshold(r) = base + factor · r².
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "engine/core/depth_noise.h"

namespace fclass {

struct LowLevelOptions {
  // --- Up vector / support plane -------------------------------------------------
  /// `--up X,Y,Z` in the sensor frame (need not be unit). When set, only planes whose
  /// normal is within `given_up_tolerance_deg` of it can be the support plane; when
  /// none is found the ground is synthetic (see SupportPlane::found).
  std::optional<Eigen::Vector3d> up;
  double given_up_tolerance_deg = 15;
  /// Without `up`: the support plane's normal must be within this angle of
  /// `expected_up` (sensor frame). The default accepts any sensor that is not looking
  /// at the floor from below or along it: -y is "up" for a level camera.
  Eigen::Vector3d expected_up = -Eigen::Vector3d::UnitY();
  double max_tilt_from_expected_deg = 75;
  double plane_threshold_base = 0.006;    ///< m, inlier band half-width at range 0
  double plane_threshold_factor = 0.006;  ///< 1/m, · range² added to the band
  int ransac_iterations = 300;            ///< per extracted plane
  int ransac_sample_points = 6000;        ///< points subsampled for hypothesis scoring
  int max_planes = 5;                     ///< planes extracted and compared
  unsigned ransac_seed = 12345;           ///< fixed: the output is deterministic
  /// A candidate's oriented normal must leave at most this fraction of the
  /// non-inlier points below it (the support plane hides what is under it).
  double max_below_fraction = 0.08;
  /// ... or at most this many times the points above it (stacked objects).
  double max_below_to_above = 1.0;
  /// Points support a plane only if their normal is within this angle of the plane's.
  double plane_normal_tolerance_deg = 25;
  /// Minimum inliers of a support plane, as a fraction of the valid points.
  double min_plane_fraction = 0.05;
  /// Percentile (0..100) of point heights along a given up that places a synthetic
  /// ground when no plane is found.
  double synthetic_ground_percentile = 0.5;

  // --- Object isolation -------------------------------------------------------------
  /// Points less than this above the plane (plus the inlier band) are removed with it.
  /// (When no cluster clears it, isolation is retried with the band alone: flat
  /// objects lying on the support.)
  double min_height_above_plane = 0.004;   ///< m
  double cluster_tolerance_base = 0.006;   ///< m, max gap between cluster neighbours
  double cluster_tolerance_factor = 0.01;  ///< 1/m, · range²
  int cluster_window = 2;                  ///< px, neighbour window radius on grids
  int min_cluster_points = 50;             ///< smaller clusters are dropped as noise
  /// Plane-level patches bounded mostly (this fraction) by object points belong to the
  /// object (a container's inside bottom); see Isolation::recovered.
  double enclosed_ground_fraction = 0.75;
  /// ... and that continue into the object without a depth jump along at least this
  /// fraction of that boundary (the floor seen through a frame is all jumps).
  double enclosed_continuous_fraction = 0.25;
  /// An object so low that the band removed with the plane takes a third or more of
  /// its height (a dish's rim and well, a bent wire or a rolled-up canopy lying on the
  /// floor) gets back the band points that continue it: grid neighbours of its points, or
  /// of points so recovered, without a depth jump, standing more than attached_min_sigmas
  /// deviations of the floor's height noise above the plane. That noise is attached_noise
  /// along the ray, projected on the plane's normal, times the scatter measured on the
  /// floor round the object (the sensor, the plane's fit and the floor's unevenness
  /// there). The band is wider than that noise (it also takes the plane's tilt and the
  /// floor far from the object); next to the object 4 deviations keep the floor out (a
  /// floor point passes with odds of 3 in 100 000, and it must touch the object). 0 turns
  /// it off. See Isolation::attached.
  double attached_min_sigmas = 4.0;
  DepthNoise attached_noise;
  /// Cluster refinement (cluster_refinement.h), seams between touching objects: regions
  /// meeting in a concave fold of at least seam_min_fold_deg along at least
  /// seam_min_links grid links; the cut stands when every piece is a solid (thinnest
  /// principal extent ≥ seam_min_solid_extent), fills at least seam_min_outline_fill of
  /// its convex outline in the image, reaches the support (within seam_max_ground_gap)
  /// or its own lower half, one piece reaches the support, and no two pieces' footprints
  /// (seam_footprint_cell squares) overlap by more than seam_max_footprint_overlap.
  bool seam_cutting = true;
  double seam_min_fold_deg = 30;
  int seam_min_links = 10;
  double seam_min_solid_extent = 0.04;  ///< m
  double seam_min_outline_fill = 0.85;
  double seam_max_ground_gap = 0.02;  ///< m
  double seam_footprint_cell = 0.01;  ///< m
  double seam_max_footprint_overlap = 0.5;
  /// ... and occluded pieces: clusters joined by at least bridge_min_lines grid lines
  /// crossing an occluder or holes (0 = off) over at most bridge_max_gap (m) on which the
  /// surface bends by at most bridge_max_bend_deg against bridge_tangent_px px per side.
  int bridge_min_lines = 10;
  double bridge_max_gap = 0.3;  ///< m
  double bridge_max_bend_deg = 25;
  int bridge_tangent_px = 8;

  // --- Normals ----------------------------------------------------------------------
  /// m, half-size of the neighbourhood on the surface; converted per pixel to a grid
  /// window radius using the scan's angular pixel pitch.
  double normal_radius = 0.015;
  int normal_min_window = 4;   ///< px, window radius bounds on organized scans
  int normal_max_window = 12;  ///< px
  int normal_k = 24;           ///< neighbours on unorganized scans

  // --- Edges ------------------------------------------------------------------------
  double jump_threshold_base = 0.004;   ///< m, depth jump between neighbours at range 0
  double jump_threshold_factor = 0.02;  ///< 1/m, · range²
  double crease_curvature = 0.035;      ///< surface variation above which a point is a crease
  /// deg: normal angle across 2 px marking a crease; also the largest normal angle
  /// between neighbours when growing over edge-band points (region_growing.h step 4).
  double crease_angle_deg = 25;

  // --- Region growing ---------------------------------------------------------------
  double smooth_angle_deg = 10;  ///< max normal angle between neighbours in one region
  int min_region_points = 30;    ///< smaller regions are merged into a neighbour or dropped
  int unorganized_k = 8;         ///< neighbours per point in the unorganized graph
  /// Stick splitting (stick_splitting.h): window radius (m) of the local scatter, the
  /// variance ratio making it linear, the fraction of a region's points that must be
  /// linear for it to be cut, and the largest direction change (deg) inside one stick.
  double stick_split_radius = 0.04;
  double stick_linearity = 5;
  double stick_split_fraction = 0.7;
  double stick_split_angle_deg = 30;
  /// Level-face splitting (level_face_splitting.h). A seat or top is level within its
  /// tilt tolerance (up to 12 deg) plus the normals' noise: 20 deg. Its points lie in a
  /// height band of half-width max(level_face_min_band, 2 sigma of level_face_noise);
  /// 1.5 cm is a cushion's or a board's unevenness at close range. A support hangs at
  /// least level_face_min_drop below it: 10 cm is more than a board's thickness and
  /// rounded edge (2-5 cm), less than the shortest legs of low furniture (25 cm).
  double level_face_angle_deg = 20;
  double level_face_min_band = 0.015;
  double level_face_min_drop = 0.1;
  DepthNoise level_face_noise;

  // --- Region graph -----------------------------------------------------------------
  int graph_window = 2;                 ///< px, links across up to this many pixels (and holes)
  int min_boundary_links = 3;           ///< fewer links: not adjacent
  double connected_fraction = 0.5;      ///< continuous link fraction making a pair connected
  double occlusion_consistency = 0.75;  ///< fraction of jump links with the same nearer side

  /// False with a one-line reason naming the field, its value and the bound.
  bool IsValid(std::string* why) const;
};

}  // namespace fclass

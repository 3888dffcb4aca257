// Fitting one primitive part (paper section 4.1) to a point set: principal axes,
// extents, stick/plate decision, proper/deformed, convexity toward the sensor, quadric,
// representative points, area and height range.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/core/depth_noise.h"
#include "engine/parts/primitive_part.h"
#include "engine/parts/quadric_fit.h"

namespace fclass {

struct PartFitOptions {
  /// A part is a stick when its elongation (max(e0/e1, L²/area), L = geodesic length
  /// along the surface) is at least this: one dimension "considerably larger" (paper
  /// 3.2). A rectangle of aspect a has elongation ≈ a + 1/a; 4 → aspect ≥ ~3.7.
  double stick_elongation = 4.0;
  /// Plates are deformed when sqrt(rms_plane² − roughness²) / extents(0) exceeds this
  /// (≈ a 2 mm sag over 10 cm).
  double plate_deformation = 0.02;
  /// Sticks are deformed when the rms distance of their skeleton (geodesic path) to its
  /// straight line, divided by the length, exceeds this.
  double stick_deformation = 0.05;
  /// Fraction of points trimmed at each end of every axis for extents and heights, so
  /// that a few stray returns do not inflate dimensions.
  double trim_fraction = 0.002;
  /// Voxel side for area, geodesic length and roughness: max(voxel_spacing_factor ·
  /// point spacing, extents(0) / max_voxels_per_length) (m).
  double voxel_spacing_factor = 2.5;
  double max_voxels_per_length = 120;
  QuadricFitOptions quadric;
  /// Fit the quadric at all (off: `quadric` stays kNone, for callers that only need the
  /// part's frame, size and kind, where the fits would cost most of the time).
  bool fit_quadric = true;
  /// The sensor's depth noise: a part that is a plate only by the width the noise adds
  /// is a stick (fitPart). Zero for exact points.
  DepthNoise depth_noise;
};

/// Size and elongation of a surface patch, as fitPart measures them: voxel-estimated
/// area (m²), geodesic length over the surface (m), thickness = area / length (m) and
/// elongation max(e0/e1, length²/area).
struct SurfaceShape {
  double area = 0, length = 0, thickness = 0, elongation = 1;
};
SurfaceShape measureShape(const std::vector<Eigen::Vector3d>& points,
                          const std::vector<int>& indices, const Eigen::Vector3d& sensor_origin,
                          const PartFitOptions& options = {});

/// The principal box of `points[i]` for i in `indices` (object frame, metres): centroid,
/// principal axes (columns, by descending variance), extents along them with
/// `trim_fraction` of the points trimmed at each end (m) and the box's centre. None of the
/// surface measures fitPart adds (area, geodesic length, quadric), so it costs a sort per
/// axis: for callers that test many unions of parts for a straight shape.
struct PrincipalBox {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero(), center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d extents = Eigen::Vector3d::Zero();
};
PrincipalBox principalBox(const std::vector<Eigen::Vector3d>& points,
                          const std::vector<int>& indices, double trim_fraction = 0.002);

/// Fits a part to `points[i]` for i in `indices` (object frame, metres). `sensor_origin`
/// (same frame) orients normals and decides convexity. `normals` (optional, one unit
/// vector per entry of `points`, NaN allowed) feeds the cylinder axis estimate; when
/// empty, normals are estimated from the points. `point_area` (optional, m² per entry of
/// `points`, e.g. the pixel footprint) gives the area; when empty the area is estimated
/// from voxel occupancy. The part's `id` is left at -1.
PrimitivePart fitPart(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& indices,
                      const Eigen::Vector3d& sensor_origin, const PartFitOptions& options = {},
                      const std::vector<Eigen::Vector3d>& normals = {},
                      const std::vector<double>& point_area = {});

}  // namespace fclass

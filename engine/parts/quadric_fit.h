// Fitting quadric surfaces (plane, cylinder, cone, sphere, ellipsoid) to a part's points
// and choosing the one that describes them best (paper section 4.1: "we match the point
// cloud of this part to quadrics").
//
// All inputs and outputs are in one frame (the object frame in the pipeline), metres.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/parts/primitive_part.h"

namespace fclass {

struct QuadricFitOptions {
  /// Fits use at most this many points (a deterministic stride over the input); the
  /// reported residual is always over all points.
  int max_fit_points = 600;
  /// m; residuals below this are sensor noise and do not distinguish models.
  double noise_floor = 0.002;
  /// Score factor per parameter beyond the plane's 3 (sphere 4, cylinder 5, cone 6,
  /// ellipsoid 9): score = max(rms, noise_floor) · (1 + penalty · (dof − 3)). At least 0:
  /// fitBestQuadric relies on the lowest possible score growing with the parameters.
  double complexity_penalty = 0.15;
  /// Fits whose radius (or any ellipsoid semi-axis) exceeds this many times the largest
  /// extent of the points are rejected as degenerate (a plane in disguise).
  double max_radius_factor = 8.0;
  /// Cylinder fits try at most this many start axes, in this order: the direction the
  /// normals are most perpendicular to (when normals are given), then the principal
  /// axes, largest variance first (1-4; 4: all of them).
  int cylinder_starts = 4;
};

/// Number of parameters of a quadric type (plane 3, sphere 4, cylinder 5, cone 6,
/// ellipsoid 9; none 0).
int quadricDof(QuadricType t);

/// Unsigned distance (m) from `p` to the fitted surface (approximate for cones and
/// ellipsoids: first-order).
double quadricDistance(const QuadricFit& q, const Eigen::Vector3d& p);

/// Least-squares plane: `center` = centroid, `axis` = unit normal (smallest principal
/// direction). Needs ≥ 3 points; otherwise type kNone.
QuadricFit fitPlane(const std::vector<Eigen::Vector3d>& pts);
/// Sphere: algebraic fit refined geometrically. ≥ 4 points.
QuadricFit fitSphere(const std::vector<Eigen::Vector3d>& pts,
                     const QuadricFitOptions& options = {});
/// Cylinder: axis candidates from the principal directions and from the normals (the
/// axis is the direction most perpendicular to all normals; `normals` may be empty,
/// otherwise one unit normal per point), circle fit across the axis, then geometric
/// refinement of axis, centre and radius. ≥ 6 points.
QuadricFit fitCylinder(const std::vector<Eigen::Vector3d>& pts,
                       const std::vector<Eigen::Vector3d>& normals = {},
                       const QuadricFitOptions& options = {});
/// Cone, refined from the best cylinder: `center` is on the axis at the points' mean
/// height, `radius` the cone radius there, `half_angle` signed (radius grows along
/// +axis when positive). ≥ 7 points.
QuadricFit fitCone(const std::vector<Eigen::Vector3d>& pts,
                   const std::vector<Eigen::Vector3d>& normals = {},
                   const QuadricFitOptions& options = {});
/// The cone refined from a cylinder already fitted to `pts` (by fitCylinder with the same
/// options); kNone when `cylinder` is not a cylinder.
QuadricFit fitConeFrom(const std::vector<Eigen::Vector3d>& pts, const QuadricFit& cylinder,
                       const QuadricFitOptions& options = {});
/// Ellipsoid with free orientation, started from the principal axes and the sphere fit
/// (its centre and radius, when sane). ≥ 10 points.
QuadricFit fitEllipsoid(const std::vector<Eigen::Vector3d>& pts,
                        const QuadricFitOptions& options = {});
/// The ellipsoid started from a sphere already fitted to `pts` (by fitSphere with the same
/// options).
QuadricFit fitEllipsoidFrom(const std::vector<Eigen::Vector3d>& pts, const QuadricFit& sphere,
                            const QuadricFitOptions& options = {});

/// Every fit above, each with its `score`; the best (lowest score) first. Degenerate
/// fits are left out.
std::vector<QuadricFit> fitQuadrics(const std::vector<Eigen::Vector3d>& pts,
                                    const std::vector<Eigen::Vector3d>& normals = {},
                                    const QuadricFitOptions& options = {});

/// The best of fitQuadrics, or type kNone when nothing fits (fewer than 3 points). Models
/// that cannot beat the best so far, even with a residual at the noise floor, are not
/// fitted: a flat plate costs one plane fit.
QuadricFit fitBestQuadric(const std::vector<Eigen::Vector3d>& pts,
                          const std::vector<Eigen::Vector3d>& normals = {},
                          const QuadricFitOptions& options = {});

}  // namespace fclass

// Closed triangle-mesh primitives from which the object generators are built.
//
// Every primitive is a closed, manifold surface (each edge in exactly two triangles)
// with outward-facing triangles, added to a TriangleMesh under one part name. Lengths in
// metres, world frame (z up).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "engine/scanner/triangle_mesh.h"

namespace fclass::synth {

/// A box with half side lengths `half` around `center`, rotated by `rotation`.
void addBox(TriangleMesh& mesh, const std::string& part, const Eigen::Vector3d& center,
            const Eigen::Vector3d& half,
            const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity());

/// A superellipsoid |x/a|^(2/e) + |y/b|^(2/e) + |z/c|^(2/e) = 1 with half sizes (a, b, c):
/// e = 1 is an ellipsoid, e → 0 a box with rounded edges. `rings` × `sectors` facets.
void addSuperellipsoid(TriangleMesh& mesh, const std::string& part, const Eigen::Vector3d& center,
                       const Eigen::Vector3d& half, double exponent, int rings = 16,
                       int sectors = 24,
                       const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity());

/// A tube of circular cross-section of radius `radius` swept along the polyline `path`
/// (at least two distinct points), capped flat at both ends, `sides` facets around.
void addTube(TriangleMesh& mesh, const std::string& part, const std::vector<Eigen::Vector3d>& path,
             double radius, int sides = 16);

/// A solid of revolution: the closed polygon `profile` of (radius ≥ 0, height) points,
/// counter-clockwise in the (r, z) half-plane, revolved about the z axis in `segments`
/// steps, then moved by `pose`. Profile points with radius 0 become poles.
void addLathe(TriangleMesh& mesh, const std::string& part,
              const std::vector<Eigen::Vector2d>& profile, int segments = 48,
              const Eigen::Affine3d& pose = Eigen::Affine3d::Identity());

/// `n` + 1 points of the circular arc center + radius·(cos a·u + sin a·v) for a from a0
/// to a1 (radians); u and v must be orthonormal.
std::vector<Eigen::Vector3d> arcPoints(const Eigen::Vector3d& center, const Eigen::Vector3d& u,
                                       const Eigen::Vector3d& v, double radius, double a0,
                                       double a1, int n);

}  // namespace fclass::synth

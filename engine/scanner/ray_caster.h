// Ray casting against a triangle mesh with Embree 3.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>

#include "engine/scanner/triangle_mesh.h"

namespace fclass {

/// The first surface a ray meets.
struct RayHit {
  double distance = 0.0;       ///< metres along the (unit) ray direction
  Eigen::Vector3d normal;      ///< unit geometric normal of the triangle hit, world frame
  std::int32_t triangle = -1;  ///< index into TriangleMesh::triangles
  std::int32_t part = -1;      ///< the triangle's part id
};

/// An Embree scene over one TriangleMesh (copied in, so the mesh need not outlive it).
/// Embree finds the triangle in single precision; the distance is then recomputed in
/// double precision against that triangle, so depths are exact to ~1e-12 m relative.
/// Not copyable; cast() is const and may be called from several threads.
class RayCaster {
 public:
  /// Builds the acceleration structure. Throws std::runtime_error when Embree fails and
  /// std::invalid_argument for an empty mesh.
  explicit RayCaster(const TriangleMesh& mesh);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  /// The nearest hit of the ray origin + t·direction with 0 < t ≤ max_distance, where
  /// `direction` is a unit vector in the world frame; nullopt when nothing is hit.
  std::optional<RayHit> cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                             double max_distance) const;

  const TriangleMesh& mesh() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fclass

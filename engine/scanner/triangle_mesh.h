// A triangle mesh whose triangles carry a part label, for the virtual scanner.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace fclass {

/// Triangles over shared vertices; triangle t belongs to part `triangle_parts[t]`, an
/// index into `part_names` (the mesh group / object it came from, or the name a
/// generator gave it, e.g. "leg_2"). Coordinates are metres in the world frame of the
/// scanner: z up, the floor is the plane z = 0.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;     ///< metres, world frame (z up)
  std::vector<Eigen::Vector3i> triangles;    ///< vertex indices, counter-clockwise outside
  std::vector<std::int32_t> triangle_parts;  ///< one part id per triangle
  std::vector<std::string> part_names;       ///< part id -> name

  /// The id of part `name`, adding it when new.
  std::int32_t partId(const std::string& name);
  /// Appends a vertex and returns its index.
  int addVertex(const Eigen::Vector3d& v);
  /// Appends triangle (a, b, c) of part `part`.
  void addTriangle(int a, int b, int c, std::int32_t part);
  /// Appends all of `other`; its parts join the parts of the same name here.
  void append(const TriangleMesh& other);
  /// Applies `transform` to every vertex.
  void transform(const Eigen::Affine3d& transform);
  /// Axis-aligned bounds of the vertices (empty box for an empty mesh).
  Eigen::AlignedBox3d bounds() const;
  /// Axis-aligned bounds of the vertices of the triangles of part `part`.
  Eigen::AlignedBox3d partBounds(std::int32_t part) const;
  bool empty() const { return triangles.empty(); }
};

/// Moves `mesh` so that it stands on the floor: lowest point at z = 0, bounding box
/// centred on the z axis.
void placeOnFloor(TriangleMesh& mesh);

}  // namespace fclass

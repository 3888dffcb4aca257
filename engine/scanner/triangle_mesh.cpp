#include "engine/scanner/triangle_mesh.h"

#include <algorithm>

namespace fclass {

std::int32_t TriangleMesh::partId(const std::string& name) {
  auto it = std::find(part_names.begin(), part_names.end(), name);
  if (it != part_names.end()) return static_cast<std::int32_t>(it - part_names.begin());
  part_names.push_back(name);
  return static_cast<std::int32_t>(part_names.size() - 1);
}

int TriangleMesh::addVertex(const Eigen::Vector3d& v) {
  vertices.push_back(v);
  return static_cast<int>(vertices.size() - 1);
}

void TriangleMesh::addTriangle(int a, int b, int c, std::int32_t part) {
  triangles.emplace_back(a, b, c);
  triangle_parts.push_back(part);
}

void TriangleMesh::append(const TriangleMesh& other) {
  const int offset = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  std::vector<std::int32_t> part_map(other.part_names.size());
  for (size_t p = 0; p < other.part_names.size(); ++p) part_map[p] = partId(other.part_names[p]);
  for (size_t t = 0; t < other.triangles.size(); ++t) {
    const Eigen::Vector3i& tri = other.triangles[t];
    addTriangle(tri[0] + offset, tri[1] + offset, tri[2] + offset,
                part_map.at(static_cast<size_t>(other.triangle_parts[t])));
  }
}

void TriangleMesh::transform(const Eigen::Affine3d& transform) {
  for (Eigen::Vector3d& v : vertices) v = transform * v;
}

Eigen::AlignedBox3d TriangleMesh::bounds() const {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& v : vertices) box.extend(v);
  return box;
}

Eigen::AlignedBox3d TriangleMesh::partBounds(std::int32_t part) const {
  Eigen::AlignedBox3d box;
  for (size_t t = 0; t < triangles.size(); ++t) {
    if (triangle_parts[t] != part) continue;
    for (int k = 0; k < 3; ++k) box.extend(vertices[static_cast<size_t>(triangles[t][k])]);
  }
  return box;
}

void placeOnFloor(TriangleMesh& mesh) {
  const Eigen::AlignedBox3d box = mesh.bounds();
  if (box.isEmpty()) return;
  const Eigen::Vector3d c = box.center();
  mesh.transform(Eigen::Affine3d(Eigen::Translation3d(-c.x(), -c.y(), -box.min().z())));
}

}  // namespace fclass

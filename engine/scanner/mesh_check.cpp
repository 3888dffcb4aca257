#include "engine/scanner/mesh_check.h"

#include <cmath>
#include <sstream>
#include <unordered_map>

#include "engine/core/error.h"

namespace fclass {

namespace {

std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

void checkMesh(const TriangleMesh& mesh, const std::string& source,
               const MeshCheckOptions& options) {
  const std::string where = source.empty() ? std::string("mesh") : source;
  if (mesh.triangles.empty()) throw InputError(where + ": mesh has no triangles (empty mesh)");
  if (mesh.triangle_parts.size() != mesh.triangles.size()) {
    throw InputError(where + ": mesh has " + std::to_string(mesh.triangles.size()) +
                     " triangles but " + std::to_string(mesh.triangle_parts.size()) +
                     " part labels");
  }
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& v = mesh.vertices[i];
    if (!v.allFinite()) {
      throw InputError(where + ": vertex " + std::to_string(i) + " has a non-finite coordinate (" +
                       fmt(v.x()) + ", " + fmt(v.y()) + ", " + fmt(v.z()) + ")");
    }
  }
  const int n = static_cast<int>(mesh.vertices.size());
  std::unordered_map<std::uint64_t, int> edge_use;
  edge_use.reserve(mesh.triangles.size() * 3);
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3i& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      if (tri[k] < 0 || tri[k] >= n) {
        throw InputError(where + ": triangle " + std::to_string(t) + " refers to vertex " +
                         std::to_string(tri[k]) + " but the mesh has " + std::to_string(n) +
                         " vertices");
      }
    }
    const std::int32_t part = mesh.triangle_parts[t];
    if (part < 0 || static_cast<size_t>(part) >= mesh.part_names.size()) {
      throw InputError(where + ": triangle " + std::to_string(t) + " has part id " +
                       std::to_string(part) + " but the mesh names " +
                       std::to_string(mesh.part_names.size()) + " parts");
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) continue;  // degenerate
    for (int k = 0; k < 3; ++k) {
      std::uint32_t a = static_cast<std::uint32_t>(tri[k]);
      std::uint32_t b = static_cast<std::uint32_t>(tri[(k + 1) % 3]);
      if (a > b) std::swap(a, b);
      ++edge_use[(static_cast<std::uint64_t>(a) << 32) | b];
    }
  }
  if (!options.allow_non_manifold) {
    // Report the smallest offending edge, so the message does not depend on hash order.
    std::uint64_t worst_key = 0;
    int worst_use = 0;
    for (const auto& [key, use] : edge_use) {
      if (use > 2 && (worst_use == 0 || key < worst_key)) {
        worst_key = key;
        worst_use = use;
      }
    }
    if (worst_use > 0) {
      throw InputError(where + ": non-manifold mesh: edge (" + std::to_string(worst_key >> 32) +
                       ", " + std::to_string(worst_key & 0xFFFFFFFFu) + ") is shared by " +
                       std::to_string(worst_use) + " triangles");
    }
  }
  const Eigen::Vector3d size = mesh.bounds().sizes();
  const double extent = size.maxCoeff();
  if (extent > options.max_extent_m) {
    throw InputError(where + ": absurd mesh size: largest extent " + fmt(extent) + " m exceeds " +
                     fmt(options.max_extent_m) + " m (wrong units?)");
  }
  if (extent < options.min_extent_m) {
    throw InputError(where + ": absurd mesh size: largest extent " + fmt(extent) + " m is below " +
                     fmt(options.min_extent_m) + " m (wrong units?)");
  }
}

}  // namespace fclass

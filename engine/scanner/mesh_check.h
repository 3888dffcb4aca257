// Validation of meshes before they are scanned.
#pragma once

#include <string>

#include "engine/scanner/triangle_mesh.h"

namespace fclass {

struct MeshCheckOptions {
  bool allow_non_manifold = false;  ///< accept edges shared by more than two triangles
  double max_extent_m = 100.0;      ///< larger bounding boxes are a units mistake
  double min_extent_m = 1e-4;       ///< smaller ones cannot be scanned meaningfully
};

/// Throws fclass::InputError, with a one-line message starting "<source>: ", when `mesh`
/// has no triangles, a non-finite vertex, a vertex index out of range, an edge shared by
/// more than two triangles (unless allowed), or a bounding-box extent (largest side, in
/// metres) outside [min_extent_m, max_extent_m].
void checkMesh(const TriangleMesh& mesh, const std::string& source,
               const MeshCheckOptions& options = {});

}  // namespace fclass

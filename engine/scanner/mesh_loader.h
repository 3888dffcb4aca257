// Loading meshes from files with Assimp (OBJ, OFF, PLY, STL, glTF, AC3D, ...).
#pragma once

#include <string>

#include "engine/scanner/mesh_check.h"
#include "engine/scanner/triangle_mesh.h"

namespace fclass {

struct MeshLoadOptions {
  double metres_per_unit = 1.0;  ///< scale of the file's coordinates (0.01 for cm)
  char up_axis = 'y';            ///< the file's up axis, 'y' (OBJ, glTF) or 'z'
  MeshCheckOptions check;        ///< applied to the loaded mesh, in metres
};

/// Loads every triangle of `path` into one TriangleMesh in the scanner's world frame
/// (metres, z up; coordinates scaled by metres_per_unit and rotated so that up_axis
/// becomes +z). Each named mesh / group / object of the file becomes a part (meshes of
/// the same name share a part; unnamed ones are called "part_<k>"). Points and lines are
/// ignored. Throws fclass::InputError (message "<path>: ...") for a missing or
/// unreadable file, a file Assimp cannot parse, and a mesh that fails checkMesh.
TriangleMesh loadMesh(const std::string& path, const MeshLoadOptions& options = {});

}  // namespace fclass

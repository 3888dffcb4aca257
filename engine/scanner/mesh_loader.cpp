#include "engine/scanner/mesh_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <array>
#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <vector>

#include "engine/core/error.h"

namespace fclass {

namespace {

Eigen::Matrix4d toEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return out;
}

void addNode(const aiScene& scene, const aiNode& node, const Eigen::Matrix4d& parent,
             const Eigen::Matrix4d& to_world, TriangleMesh& out) {
  const Eigen::Matrix4d local = parent * toEigen(node.mTransformation);
  const Eigen::Matrix4d full = to_world * local;
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[i]];
    std::string name = mesh.mName.C_Str();
    if (name.empty()) name = node.mName.C_Str();
    if (name.empty()) name = "part_" + std::to_string(out.part_names.size());
    const std::int32_t part = out.partId(name);
    // Vertices at exactly the same position within one mesh are joined (file formats such
    // as STL repeat them per face) so that shared edges can be counted. Non-finite
    // vertices are kept apart, for checkMesh to report.
    std::map<std::array<float, 3>, int> joined;
    std::vector<int> index(mesh.mNumVertices);
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      const std::array<float, 3> key{p.x, p.y, p.z};
      const bool finite = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
      if (finite) {
        auto it = joined.find(key);
        if (it != joined.end()) {
          index[v] = it->second;
          continue;
        }
      }
      const Eigen::Vector4d w = full * Eigen::Vector4d(p.x, p.y, p.z, 1.0);
      index[v] = out.addVertex(w.head<3>());
      if (finite) joined.emplace(key, index[v]);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines
      out.addTriangle(index[face.mIndices[0]], index[face.mIndices[1]], index[face.mIndices[2]],
                      part);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    addNode(scene, *node.mChildren[c], local, to_world, out);
  }
}

}  // namespace

TriangleMesh loadMesh(const std::string& path, const MeshLoadOptions& options) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path + ": mesh file not found");
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path + ": is a directory, not a mesh file");
  }
  if (!std::ifstream(path).good()) throw InputError(path + ": cannot open mesh file");
  if (!(options.metres_per_unit > 0.0) || !std::isfinite(options.metres_per_unit)) {
    throw InputError(path + ": metres per unit must be positive, got " +
                     std::to_string(options.metres_per_unit));
  }
  if (options.up_axis != 'y' && options.up_axis != 'z') {
    throw InputError(path + ": up axis must be y or z, got '" + std::string(1, options.up_axis) +
                     "'");
  }
  Assimp::Importer importer;
  // No aiProcess_FindInvalidData / JoinIdenticalVertices: bad data (NaN vertices) must be
  // reported, not silently repaired or merged away; addNode joins vertices itself.
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate);
  if (scene == nullptr) {
    std::string why = importer.GetErrorString();
    while (!why.empty() && (why.back() == '\n' || why.back() == '\r')) why.pop_back();
    for (char& c : why) c = (c == '\n' || c == '\r') ? ' ' : c;
    throw InputError(path + ": cannot read mesh: " + why);
  }
  TriangleMesh out;
  if (scene->mRootNode != nullptr) {
    Eigen::Matrix4d to_world = Eigen::Matrix4d::Identity() * options.metres_per_unit;
    to_world(3, 3) = 1.0;
    if (options.up_axis == 'y') {
      // (x, y, z) -> (x, -z, y): the file's +y becomes +z.
      Eigen::Matrix4d rot = Eigen::Matrix4d::Zero();
      rot(0, 0) = 1.0;
      rot(1, 2) = -1.0;
      rot(2, 1) = 1.0;
      rot(3, 3) = 1.0;
      to_world = rot * to_world;
    }
    addNode(*scene, *scene->mRootNode, Eigen::Matrix4d::Identity(), to_world, out);
  }
  checkMesh(out, path, options.check);
  return out;
}

}  // namespace fclass

#include "engine/scanner/mesh_check.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "engine/core/error.h"
#include "tests/scanner/test_meshes.h"

namespace {

std::string errorOf(const fclass::TriangleMesh& m, const fclass::MeshCheckOptions& o = {}) {
  try {
    fclass::checkMesh(m, "m.obj", o);
  } catch (const fclass::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a closed box passes the mesh checks") {
  fclass::TriangleMesh m;
  fclass::test::addBox(m, {0, 0, 0}, {1, 1, 1}, "box");
  CHECK(errorOf(m).empty());
}

TEST_CASE("bad meshes are rejected with a message naming the problem") {
  fclass::TriangleMesh empty;
  CHECK(errorOf(empty) == "m.obj: mesh has no triangles (empty mesh)");

  fclass::TriangleMesh nan_mesh;
  fclass::test::addBox(nan_mesh, {0, 0, 0}, {1, 1, 1}, "box");
  nan_mesh.vertices[3].y() = std::nan("");
  CHECK(errorOf(nan_mesh) == "m.obj: vertex 3 has a non-finite coordinate (1, nan, 0)");

  fclass::TriangleMesh fin;  // three triangles on edge (0, 1)
  fclass::test::addBox(fin, {0, 0, 0}, {1, 1, 1}, "box");
  const int extra = fin.addVertex({0.5, -1, 0});
  fin.addTriangle(0, 1, extra, 0);
  CHECK(errorOf(fin) == "m.obj: non-manifold mesh: edge (0, 1) is shared by 3 triangles");
  fclass::MeshCheckOptions lenient;
  lenient.allow_non_manifold = true;
  CHECK(errorOf(fin, lenient).empty());

  fclass::TriangleMesh huge;
  fclass::test::addBox(huge, {0, 0, 0}, {1e9, 1, 1}, "box");
  CHECK(errorOf(huge) ==
        "m.obj: absurd mesh size: largest extent 1e+09 m exceeds 100 m (wrong units?)");

  fclass::TriangleMesh tiny;
  fclass::test::addBox(tiny, {0, 0, 0}, {1e-6, 1e-6, 1e-6}, "box");
  CHECK(errorOf(tiny) ==
        "m.obj: absurd mesh size: largest extent 1e-06 m is below 0.0001 m (wrong units?)");

  fclass::TriangleMesh bad_index;
  fclass::test::addBox(bad_index, {0, 0, 0}, {1, 1, 1}, "box");
  bad_index.addTriangle(0, 1, 99, 0);
  CHECK(errorOf(bad_index) == "m.obj: triangle 12 refers to vertex 99 but the mesh has 8 vertices");
}

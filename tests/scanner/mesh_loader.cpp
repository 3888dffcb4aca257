#include "engine/scanner/mesh_loader.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "engine/core/error.h"
#include "tests/scanner/test_meshes.h"

namespace {

std::filesystem::path tempDir() {
  const auto dir = std::filesystem::temp_directory_path() / "fclass_test_mesh_loader";
  std::filesystem::create_directories(dir);
  return dir;
}

std::string writeText(const std::string& name, const std::string& text) {
  const std::string path = (tempDir() / name).string();
  std::ofstream(path) << text;
  return path;
}

std::string loadError(const std::string& path, const fclass::MeshLoadOptions& o = {}) {
  try {
    fclass::loadMesh(path, o);
  } catch (const fclass::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("an OBJ with two objects loads as two named parts, y up turned to z up") {
  fclass::TriangleMesh src;
  fclass::test::addBox(src, {0, 0, 0}, {1, 2, 3}, "box");
  fclass::test::addCylinderAlongY(src, 3, 0, 0.5, 0, 1, 16, "cylinder");
  const std::string path = (tempDir() / "two.obj").string();
  fclass::test::writeObj(src, path);

  const fclass::TriangleMesh m = fclass::loadMesh(path);
  REQUIRE(m.part_names == std::vector<std::string>{"box", "cylinder"});
  CHECK(m.triangles.size() == src.triangles.size());
  // File y (0..2 for the box) is world z; file z (0..3) is world -y.
  const auto box = m.partBounds(0);
  CHECK(box.min().z() == Approx(0.0));
  CHECK(box.max().z() == Approx(2.0));
  CHECK(box.min().y() == Approx(-3.0));
  CHECK(box.max().y() == Approx(0.0));

  fclass::MeshLoadOptions cm;
  cm.metres_per_unit = 0.01;
  cm.up_axis = 'z';
  const auto scaled = fclass::loadMesh(path, cm).partBounds(0);
  CHECK(scaled.max().x() == Approx(0.01));
  CHECK(scaled.max().z() == Approx(0.03));
}

TEST_CASE("OFF, PLY and STL files load too") {
  const std::string off = writeText(
      "tet.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  CHECK(fclass::loadMesh(off).triangles.size() == 4);
  const std::string ply =
      writeText("tet.ply",
                "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
                "property float y\nproperty float z\nelement face 4\n"
                "property list uchar int vertex_indices\nend_header\n"
                "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  CHECK(fclass::loadMesh(ply).triangles.size() == 4);
  const std::string stl = writeText("tri.stl",
                                    "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                                    "vertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n");
  CHECK(fclass::loadMesh(stl).triangles.size() == 1);
}

TEST_CASE("bad mesh files give one-line input errors") {
  const std::string missing = (tempDir() / "missing.obj").string();
  CHECK(loadError(missing) == missing + ": mesh file not found");

  const std::string empty = writeText("empty.obj", "# nothing\n");
  CHECK(loadError(empty).rfind(empty + ": ", 0) == 0);

  const std::string nan = writeText("nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
  const std::string nan_msg = loadError(nan);
  CHECK(nan_msg.rfind(nan + ": ", 0) == 0);
  CHECK(nan_msg.find("non-finite") != std::string::npos);

  const std::string huge = writeText("huge.obj",
                                     "v 0 0 0\nv 1e9 0 0\nv 0 1e9 0\nv 0 0 1e9\nf 1 3 2\nf 1 2 4\n"
                                     "f 1 4 3\nf 2 3 4\n");
  CHECK(loadError(huge) ==
        huge + ": absurd mesh size: largest extent 1e+09 m exceeds 100 m (wrong units?)");

  // Three faces on the edge (1, 2): a fin.
  const std::string fin = writeText(
      "fin.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 2 5\n");
  CHECK(loadError(fin).find(fin + ": non-manifold mesh: edge (0, 1) is shared by 3 triangles") ==
        0);

  const std::string garbage = writeText("garbage.obj", "this is not a mesh \x01\x02\n");
  CHECK(loadError(garbage).rfind(garbage + ": ", 0) == 0);
  CHECK(loadError(tempDir().string()) == tempDir().string() + ": is a directory, not a mesh file");
}

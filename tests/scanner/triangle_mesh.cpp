#include "engine/scanner/triangle_mesh.h"

#include <catch2/catch.hpp>

#include "tests/scanner/test_meshes.h"

TEST_CASE("parts are found by name and merged on append") {
  fclass::TriangleMesh a;
  CHECK(a.partId("seat") == 0);
  CHECK(a.partId("leg") == 1);
  CHECK(a.partId("seat") == 0);
  fclass::test::addBox(a, {0, 0, 0}, {1, 1, 1}, "leg");
  fclass::TriangleMesh b;
  fclass::test::addBox(b, {2, 0, 0}, {3, 1, 1}, "back");
  fclass::test::addBox(b, {4, 0, 0}, {5, 1, 1}, "leg");
  a.append(b);
  REQUIRE(a.part_names == std::vector<std::string>{"seat", "leg", "back"});
  REQUIRE(a.triangles.size() == 36);
  CHECK(a.triangle_parts[12] == 2);  // first triangle of b's "back"
  CHECK(a.triangle_parts[24] == 1);  // b's "leg" joined a's "leg"
  CHECK(a.triangles[12][0] >= 8);    // indices shifted past a's vertices
  CHECK(a.partBounds(1).max().x() == 5.0);
  CHECK(a.partBounds(2).min().x() == 2.0);
  CHECK(a.partBounds(0).isEmpty());
}

TEST_CASE("placeOnFloor centres the mesh on the z axis with its lowest point at z = 0") {
  fclass::TriangleMesh m;
  fclass::test::addBox(m, {1, 2, 3}, {3, 6, 4}, "box");
  fclass::placeOnFloor(m);
  const auto box = m.bounds();
  CHECK(box.min().z() == 0.0);
  CHECK(box.max().z() == 1.0);
  CHECK(box.min().x() == -1.0);
  CHECK(box.max().y() == 2.0);
}

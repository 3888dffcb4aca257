#include "engine/scanner/ray_caster.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "tests/scanner/test_meshes.h"

TEST_CASE("rays onto a box hit its faces at the exact distance") {
  fclass::TriangleMesh m;
  fclass::test::addBox(m, {-0.5, -0.5, 2.0}, {0.5, 0.5, 3.0}, "box");
  const fclass::RayCaster caster(m);
  for (double x : {-0.4, -0.1, 0.0, 0.23, 0.49}) {
    for (double y : {-0.45, 0.0, 0.31}) {
      const Eigen::Vector3d dir = Eigen::Vector3d(x, y, 2.0).normalized();
      const auto hit = caster.cast(Eigen::Vector3d::Zero(), dir, 100.0);
      REQUIRE(hit);
      CHECK(std::abs(hit->distance * dir.z() - 2.0) < 1e-9);
      CHECK(std::abs(hit->normal.z()) == Approx(1.0));
      CHECK(hit->part == 0);
    }
  }
  CHECK_FALSE(caster.cast(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 1, 0), 100.0));
  CHECK_FALSE(caster.cast(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1), 1.5));
  // From inside the box, the far face is hit.
  const auto inside = caster.cast(Eigen::Vector3d(0, 0, 2.5), Eigen::Vector3d(0, 0, 1), 10.0);
  REQUIRE(inside);
  CHECK(inside->distance == Approx(0.5).margin(1e-12));
}

TEST_CASE("rays onto a finely faceted cylinder match the analytic cylinder within 1e-6 m") {
  const double r = 0.3, cz = 2.0;
  fclass::TriangleMesh m;
  fclass::test::addCylinderAlongY(m, 0.0, cz, r, -0.5, 0.5, 4096, "cylinder");
  const fclass::RayCaster caster(m);
  int checked = 0;
  for (double x = -0.22; x <= 0.22; x += 0.02) {
    for (double y : {-0.3, 0.0, 0.2}) {
      const Eigen::Vector3d d = Eigen::Vector3d(x, y, 1.7).normalized();
      // |t d_xz - (0, cz)|² = r²  ->  t² (dx² + dz²) - 2 t dz cz + cz² - r² = 0
      const double a = d.x() * d.x() + d.z() * d.z();
      const double b = -2.0 * d.z() * cz;
      const double c = cz * cz - r * r;
      const double t = (-b - std::sqrt(b * b - 4 * a * c)) / (2 * a);
      const auto hit = caster.cast(Eigen::Vector3d::Zero(), d, 100.0);
      REQUIRE(hit);
      CHECK(std::abs(hit->distance * d.z() - t * d.z()) < 1e-6);
      ++checked;
    }
  }
  CHECK(checked == 69);
}

TEST_CASE("the part of the triangle hit is reported") {
  fclass::TriangleMesh m;
  fclass::test::addBox(m, {-1, -1, 2}, {0, 1, 3}, "left");
  fclass::test::addBox(m, {0.1, -1, 4}, {1, 1, 5}, "right");
  const fclass::RayCaster caster(m);
  const auto l = caster.cast({0, 0, 0}, Eigen::Vector3d(-0.2, 0, 1).normalized(), 100);
  const auto r = caster.cast({0, 0, 0}, Eigen::Vector3d(0.1, 0, 1).normalized(), 100);
  REQUIRE(l);
  REQUIRE(r);
  CHECK(m.part_names[static_cast<size_t>(l->part)] == "left");
  CHECK(m.part_names[static_cast<size_t>(r->part)] == "right");
  CHECK(r->distance * Eigen::Vector3d(0.1, 0, 1).normalized().z() == Approx(4.0));
  CHECK_THROWS_AS(fclass::RayCaster(fclass::TriangleMesh{}), std::invalid_argument);
}

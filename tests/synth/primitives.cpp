#include "engine/synth/primitives.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "engine/scanner/mesh_check.h"
#include "tests/synth/mesh_properties.h"

using fclass::TriangleMesh;

TEST_CASE("a box is closed, outward and of the right volume") {
  TriangleMesh m;
  const Eigen::Matrix3d rot =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  fclass::synth::addBox(m, "b", {1, 2, 3}, {0.1, 0.2, 0.3}, rot);
  CHECK(fclass::test::isClosed(m));
  CHECK(fclass::test::signedVolume(m) == Approx(0.2 * 0.4 * 0.6));
  CHECK(m.part_names == std::vector<std::string>{"b"});
}

TEST_CASE("a superellipsoid approaches an ellipsoid or a box") {
  TriangleMesh round, boxy;
  fclass::synth::addSuperellipsoid(round, "s", {0, 0, 0}, {0.1, 0.2, 0.3}, 1.0, 64, 128);
  fclass::synth::addSuperellipsoid(boxy, "s", {0, 0, 0}, {0.1, 0.2, 0.3}, 0.05, 64, 128);
  CHECK(fclass::test::isClosed(round));
  CHECK(fclass::test::isClosed(boxy));
  CHECK(fclass::test::signedVolume(round) ==
        Approx(4.0 / 3.0 * M_PI * 0.1 * 0.2 * 0.3).epsilon(0.01));
  CHECK(fclass::test::signedVolume(boxy) == Approx(0.2 * 0.4 * 0.6).epsilon(0.05));
  CHECK(round.bounds().max().z() == Approx(0.3));
}

TEST_CASE("a tube along a bent path is closed and as long as its path") {
  TriangleMesh straight, bent;
  fclass::synth::addTube(straight, "t", {{0, 0, 0}, {0, 0, 1}}, 0.1, 256);
  CHECK(fclass::test::isClosed(straight));
  CHECK(fclass::test::signedVolume(straight) == Approx(M_PI * 0.01).epsilon(1e-3));
  const auto arc = fclass::synth::arcPoints({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0.5, 0, M_PI, 64);
  REQUIRE(arc.size() == 65);
  CHECK(arc.back().isApprox(Eigen::Vector3d(-0.5, 0, 0), 1e-12));
  fclass::synth::addTube(bent, "t", arc, 0.02, 16);
  CHECK(fclass::test::isClosed(bent));
  CHECK(fclass::test::signedVolume(bent) > 0);
  CHECK_THROWS_AS(fclass::synth::addTube(bent, "t", {{0, 0, 0}, {0, 0, 0}}, 0.1),
                  std::invalid_argument);
}

TEST_CASE("a lathe of a rectangle is a closed cylinder and a cup profile has a cavity") {
  TriangleMesh cyl, cup;
  fclass::synth::addLathe(cyl, "c", {{0, 0}, {0.1, 0}, {0.1, 0.2}, {0, 0.2}}, 512);
  CHECK(fclass::test::isClosed(cyl));
  CHECK(fclass::test::signedVolume(cyl) == Approx(M_PI * 0.01 * 0.2).epsilon(1e-3));
  // Outer r = 0.05, inner r = 0.045, height 0.1, bottom 0.01.
  fclass::synth::addLathe(
      cup, "c", {{0, 0}, {0.05, 0}, {0.05, 0.1}, {0.045, 0.1}, {0.045, 0.01}, {0, 0.01}}, 512);
  CHECK(fclass::test::isClosed(cup));
  const double expected = M_PI * (0.05 * 0.05 * 0.1 - 0.045 * 0.045 * 0.09);
  CHECK(fclass::test::signedVolume(cup) == Approx(expected).epsilon(1e-3));
  CHECK_NOTHROW(fclass::checkMesh(cup, "cup"));
}

#include "engine/synth/clutter.h"

#include <catch2/catch.hpp>

#include "engine/core/error.h"
#include "engine/scanner/mesh_check.h"
#include "tests/synth/mesh_properties.h"

TEST_CASE("sticks lie on the floor around the object without touching it") {
  const Eigen::AlignedBox3d object(Eigen::Vector3d(-0.2, -0.2, 0), Eigen::Vector3d(0.2, 0.2, 0.9));
  fclass::TriangleMesh scene;
  fclass::Rng rng(5);
  fclass::synth::ClutterOptions o;
  o.count = 12;
  const auto box = fclass::synth::addClutterSticks(scene, object, o, rng);
  REQUIRE(scene.part_names.size() == 12);
  CHECK(scene.part_names.front() == "stick_0");
  CHECK(scene.part_names.back() == "stick_11");
  CHECK_NOTHROW(fclass::checkMesh(scene, "clutter"));
  CHECK(box.min().z() == Approx(0.0).margin(1e-9));
  CHECK(box.max().z() <= 0.0101);
  for (std::int32_t p = 0; p < 12; ++p) {
    CHECK(fclass::test::isClosed(scene, p));
    const auto b = scene.partBounds(p);
    const double len = b.sizes().head<2>().norm();
    CHECK(len > 0.04);
    CHECK(len < 0.21);
  }
  for (const auto& v : scene.vertices) {
    // No vertex inside the footprint grown by the gap minus the stick radius.
    const bool inside =
        v.x() > -0.2 - 0.014 && v.x() < 0.2 + 0.014 && v.y() > -0.2 - 0.014 && v.y() < 0.2 + 0.014;
    CHECK_FALSE(inside);
  }
}

TEST_CASE("clutter is reproducible and fails clearly when it cannot fit") {
  const Eigen::AlignedBox3d object(Eigen::Vector3d(-0.1, -0.1, 0), Eigen::Vector3d(0.1, 0.1, 0.2));
  fclass::synth::ClutterOptions o;
  o.count = 5;
  fclass::TriangleMesh a, b;
  fclass::Rng ra(1), rb(1);
  fclass::synth::addClutterSticks(a, object, o, ra);
  fclass::synth::addClutterSticks(b, object, o, rb);
  CHECK(a.vertices == b.vertices);
  o.count = 400;
  o.ring_m = 0.05;
  fclass::TriangleMesh c;
  fclass::Rng rc(1);
  CHECK_THROWS_AS(fclass::synth::addClutterSticks(c, object, o, rc), fclass::InputError);
  o.count = 0;
  fclass::TriangleMesh d;
  CHECK(fclass::synth::addClutterSticks(d, object, o, rc).isEmpty());
  CHECK(d.empty());
}

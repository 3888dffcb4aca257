#include "engine/synth/clutter.h"

#include <catch2/catch.hpp>

#include "engine/core/error.h"
#include "engine/scanner/mesh_check.h"
#include "engine/synth/primitives.h"
#include "tests/synth/mesh_properties.h"

namespace {

/// A 0.5 x 0.5 x 0.9 m box standing on the floor, centred on the origin: furniture-sized,
/// so the sticks keep their full sizes.
fclass::TriangleMesh object() {
  fclass::TriangleMesh m;
  fclass::synth::addBox(m, "object", {0, 0, 0.45}, {0.25, 0.25, 0.45});
  return m;
}

double distanceToBox2d(const Eigen::Vector3d& p, const Eigen::AlignedBox3d& box) {
  const double dx = std::max({box.min().x() - p.x(), 0.0, p.x() - box.max().x()});
  const double dy = std::max({box.min().y() - p.y(), 0.0, p.y() - box.max().y()});
  return std::hypot(dx, dy);
}

}  // namespace

TEST_CASE("sticks stand and lie 0.1-0.7 m around the object, some leaning on it") {
  fclass::TriangleMesh scene = object();
  const Eigen::AlignedBox3d footprint = scene.bounds();
  fclass::synth::ClutterOptions o;
  o.count = 30;
  fclass::synth::addClutterSticks(scene, footprint, o, 5);
  REQUIRE(scene.part_names.size() == 31);
  CHECK(scene.part_names[1] == "stick_0");
  CHECK(scene.part_names.back() == "stick_29");
  CHECK_NOTHROW(fclass::checkMesh(scene, "clutter"));
  int standing = 0, leaning = 0, lying = 0;
  for (std::int32_t p = 1; p <= 30; ++p) {
    INFO(scene.part_names[size_t(p)]);
    CHECK(fclass::test::isClosed(scene, p));
    const auto b = scene.partBounds(p);
    // a bent stick's end cap is square to its tilted end: it sinks at most its radius
    CHECK(b.min().z() >= -0.025);
    double nearest = INFINITY, farthest = 0;
    for (size_t t = 0; t < scene.triangles.size(); ++t) {
      if (scene.triangle_parts[t] != p) continue;
      for (int k = 0; k < 3; ++k) {
        const double d = distanceToBox2d(scene.vertices[size_t(scene.triangles[t][k])], footprint);
        nearest = std::min(nearest, d);
        farthest = std::max(farthest, d);
      }
    }
    CHECK(farthest <= 0.7 + 0.04);  // the band, plus a tube's radius and bend
    // standing: a rod of at most 2.5 cm radius bowing by at most 0.1 m; a lying one
    // spans at least cos(35 deg) of its 0.3 m
    const bool upright = b.sizes().head<2>().norm() < 0.2;
    if (nearest < 0.005) {
      ++leaning;  // its side rests on the object's
    } else if (upright) {
      CHECK(nearest > 0.1 - 0.025);  // centre line 0.1 m away, less a radius
      ++standing;
    } else {
      CHECK(nearest > 0.1 - 0.015);
      ++lying;
    }
  }
  CHECK(standing == 11);
  CHECK(leaning == 11);
  CHECK(lying == 8);
}

TEST_CASE("a larger clutter count adds sticks to the smaller one's: a nested series") {
  fclass::TriangleMesh five = object(), twelve = object();
  fclass::synth::ClutterOptions o;
  o.count = 5;
  fclass::synth::addClutterSticks(five, five.bounds(), o, 9);
  o.count = 12;
  fclass::synth::addClutterSticks(twelve, twelve.bounds(), o, 9);
  REQUIRE(twelve.vertices.size() > five.vertices.size());
  CHECK(std::equal(five.vertices.begin(), five.vertices.end(), twelve.vertices.begin()));
  CHECK(std::equal(five.triangles.begin(), five.triangles.end(), twelve.triangles.begin()));
}

TEST_CASE("with a view, every stick is placed where the sensor sees it") {
  fclass::TriangleMesh scene = object();
  const Eigen::AlignedBox3d footprint = scene.bounds();
  fclass::synth::ClutterView view{fclass::orbitPose(footprint.center(), 30, 30, 3.0),
                                  fclass::SensorOptions{}};
  fclass::synth::ClutterOptions o;
  o.count = 20;
  fclass::synth::addClutterSticks(scene, footprint, o, 3, view);
  const size_t object_vertices = object().vertices.size();
  for (size_t i = object_vertices; i < scene.vertices.size(); ++i) {
    const auto px = view.sensor.project(view.pose.toSensor(scene.vertices[i]));
    REQUIRE(px);
    // centre lines are kept 8 px inside; a tube's surface is at most its radius off it
    CHECK(px->x() >= 0);
    CHECK(px->y() >= 0);
    CHECK(px->x() <= view.sensor.width - 1);
    CHECK(px->y() <= view.sensor.height - 1);
  }
}

TEST_CASE("clutter is reproducible and fails clearly when it cannot fit") {
  fclass::synth::ClutterOptions o;
  o.count = 5;
  fclass::TriangleMesh a = object(), b = object();
  fclass::synth::addClutterSticks(a, a.bounds(), o, 1);
  fclass::synth::addClutterSticks(b, b.bounds(), o, 1);
  CHECK(a.vertices == b.vertices);
  o.count = 400;
  o.max_distance_m = 0.12;
  fclass::TriangleMesh c = object();
  CHECK_THROWS_WITH(fclass::synth::addClutterSticks(c, c.bounds(), o, 1),
                    Catch::StartsWith("clutter: could not place stick "));
  o.count = 0;
  fclass::TriangleMesh d;
  CHECK(fclass::synth::addClutterSticks(d, d.bounds(), o, 1).isEmpty());
  CHECK(d.empty());
}

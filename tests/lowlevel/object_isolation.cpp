#include "engine/lowlevel/object_isolation.h"

#include <catch2/catch.hpp>

#include "engine/lowlevel/low_level.h"
#include "tests/lowlevel/scenes.h"

using fclass::LowLevelOptions;

TEST_CASE("a box on the floor is isolated with its points", "[lowlevel]") {
  auto scene = fclass::test::boxOnFloor();
  const fclass::Scan scan = scene.render();
  const auto r = fclass::runLowLevel(scan, LowLevelOptions{});
  REQUIRE(r.clusters.size() == 1);
  // Box pixels higher than the removed band (plane band + min height, ~1.7 cm here).
  const Eigen::Matrix3d rot = scene.rotation();
  std::size_t box_pixels = 0, box_high = 0;
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    if (scene.hit[i] != 1) continue;
    ++box_pixels;
    const double z = (rot * scan.points[i].cast<double>() + scene.eye).z();
    box_high += z > 0.02;
  }
  int floor_in_object = 0;
  for (int i : r.object_indices) floor_in_object += scene.hit[i] == 0;
  CHECK(floor_in_object == 0);
  CHECK(r.object_indices.size() >= box_high);
  CHECK(r.object_indices.size() <= box_pixels);
  CHECK(r.clusters[0].max_height == Approx(0.2).margin(0.01));
  for (std::size_t i = 0; i < scan.points.size(); ++i)
    if (r.cluster_of[i] == 0) REQUIRE(scene.hit[i] == 1);
}

TEST_CASE("two objects apart are two clusters, the larger first", "[lowlevel]") {
  auto scene = fclass::test::boxOnFloor();
  scene.cylinders.push_back({{0.3, 0.0}, 0.04, 0.0, 0.12});
  const fclass::Scan scan = scene.render();
  const auto r = fclass::runLowLevel(scan, LowLevelOptions{});
  REQUIRE(r.clusters.size() == 2);
  CHECK(r.clusters[0].point_indices.size() > r.clusters[1].point_indices.size());
  CHECK(scene.hit[r.clusters[0].point_indices.front()] == 1);  // the box
  CHECK(scene.hit[r.clusters[1].point_indices.front()] == 2);  // the cylinder (clutter)
  CHECK(r.clusters[1].max_height == Approx(0.12).margin(0.01));
  CHECK(r.object_indices == r.clusters[0].point_indices);
}

TEST_CASE("the inside bottom of an open container stays with the object", "[lowlevel]") {
  // An open box (four 1 cm walls, no top) seen from above: its inside floor is at
  // ground level but enclosed by the walls.
  fclass::test::SyntheticScene s;
  const double h = 0.12;
  s.boxes.push_back({{-0.1, -0.1, 0}, {0.1, -0.09, h}});
  s.boxes.push_back({{-0.1, 0.09, 0}, {0.1, 0.1, h}});
  s.boxes.push_back({{-0.1, -0.1, 0}, {-0.09, 0.1, h}});
  s.boxes.push_back({{0.09, -0.1, 0}, {0.1, 0.1, h}});
  s.boxes.push_back({{-0.09, -0.09, 0}, {0.09, 0.09, 0.005}});  // its 5 mm thick bottom
  s.eye = {0, -0.5, 0.7};
  s.target = {0, 0, 0};
  s.noise_k = 1.5e-3;
  const fclass::Scan scan = s.render();
  const auto r = fclass::runLowLevel(scan, LowLevelOptions{});
  REQUIRE(r.ground.found);
  int bottom = 0, bottom_in_object = 0;
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    if (s.hit[i] != 5) continue;
    ++bottom;
    bottom_in_object += r.cluster_of[i] == 0;
  }
  REQUIRE(bottom > 1000);
  CHECK(bottom_in_object > 0.95 * bottom);
  // ... and is no longer counted as ground.
  for (int i : r.ground.inliers) REQUIRE(s.hit[i] != 5);
}

TEST_CASE("the floor seen through a raised frame stays ground", "[lowlevel]") {
  // A square ring of 2 cm bars on four legs, 10 cm above the floor, seen from above:
  // the floor inside the ring is enclosed by the bars but only across depth jumps.
  fclass::test::SyntheticScene s;
  const double a = 0.15, t = 0.02, z0 = 0.10, z1 = 0.12;
  s.boxes.push_back({{-a, -a, z0}, {a, -a + t, z1}});
  s.boxes.push_back({{-a, a - t, z0}, {a, a, z1}});
  s.boxes.push_back({{-a, -a, z0}, {-a + t, a, z1}});
  s.boxes.push_back({{a - t, -a, z0}, {a, a, z1}});
  for (double x : {-a, a - t})
    for (double y : {-a, a - t}) s.boxes.push_back({{x, y, 0}, {x + t, y + t, z0}});
  s.eye = {0, -0.3, 0.9};
  s.target = {0, 0, 0};
  s.noise_k = 1.5e-3;
  const fclass::Scan scan = s.render();
  const auto r = fclass::runLowLevel(scan, LowLevelOptions{});
  REQUIRE(r.ground.found);
  const Eigen::Matrix3d rot = s.rotation();
  int inside = 0, inside_object = 0;
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    if (s.hit[i] != 0) continue;
    const Eigen::Vector3d pw = rot * scan.points[i].cast<double>() + s.eye;
    if (std::abs(pw.x()) > a - t - 0.01 || std::abs(pw.y()) > a - t - 0.01) continue;
    ++inside;
    inside_object += r.cluster_of[i] >= 0;
  }
  REQUIRE(inside > 1000);
  CHECK(inside_object == 0);
  // Without the continuity requirement the patch would be taken for a container bottom.
  LowLevelOptions loose;
  loose.enclosed_continuous_fraction = 0;
  const auto l = fclass::runLowLevel(scan, loose);
  int loose_object = 0;
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    if (s.hit[i] != 0) continue;
    const Eigen::Vector3d pw = rot * scan.points[i].cast<double>() + s.eye;
    if (std::abs(pw.x()) > a - t - 0.01 || std::abs(pw.y()) > a - t - 0.01) continue;
    loose_object += l.cluster_of[i] >= 0;
  }
  CHECK(loose_object > 0.9 * inside);
}

TEST_CASE("a board lying on the floor keeps what the band took, read against the floor's noise",
          "[lowlevel]") {
  // A 0.3 m square board with 1 cm rims 2.5 cm high along two opposite edges (open at
  // the other two: no enclosed patch), 8 mm thick, seen from 0.7 m. The band removed
  // with the plane is 1.3 cm there: it takes the board and half of the rims.
  fclass::test::SyntheticScene s;
  const double a = 0.15, t = 0.01, rim = 0.025;
  s.boxes.push_back({{-a, -a, 0}, {a, a, 0.008}});  // hit 1: the board
  s.boxes.push_back({{-a, -a, 0}, {a, -a + t, rim}});
  s.boxes.push_back({{-a, a - t, 0}, {a, a, rim}});
  s.eye = {0, -0.3, 0.6};
  s.target = {0, 0, 0};
  s.noise_k = 1.5e-3;
  const fclass::Scan scan = s.render();
  const auto count = [&](const LowLevelOptions& o, int* floor_in) {
    const auto r = fclass::runLowLevel(scan, o);
    REQUIRE(r.ground.found);
    int bottom = 0, in = 0;
    *floor_in = 0;
    for (std::size_t i = 0; i < scan.points.size(); ++i) {
      if (s.hit[i] == 1) ++bottom, in += r.cluster_of[i] == 0;
      if (s.hit[i] == 0) *floor_in += r.cluster_of[i] >= 0;
    }
    REQUIRE(bottom > 5000);
    return static_cast<double>(in) / bottom;
  };
  int floor_in = 0;
  // Continuing the rims, 8 mm up: more than 4 sigma of the floor's noise beside it (the
  // scene's floor scatters 1.4 mm in height there).
  CHECK(count(LowLevelOptions{}, &floor_in) > 0.9);
  CHECK(floor_in < 20);  // the floor beside it stays ground but for a few noise outliers
  LowLevelOptions off;
  off.attached_min_sigmas = 0;
  CHECK(count(off, &floor_in) < 0.05);
}

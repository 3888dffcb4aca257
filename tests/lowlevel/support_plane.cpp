#include "engine/lowlevel/support_plane.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "engine/lowlevel/low_level.h"
#include "engine/lowlevel/neighbourhood.h"
#include "engine/lowlevel/normals.h"
#include "tests/lowlevel/scenes.h"

using fclass::LowLevelOptions;
using fclass::UpSource;

namespace {
double degrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180 / M_PI;
}
}  // namespace

TEST_CASE("the floor under a box is the support plane, at the right distance", "[lowlevel]") {
  auto scene = fclass::test::boxOnFloor();
  const fclass::Scan scan = scene.render();
  const auto r = fclass::runLowLevel(scan, LowLevelOptions{});
  REQUIRE(r.ground.found);
  CHECK(r.ground.source == UpSource::kSupportPlane);
  CHECK(degrees(r.ground.normal, scene.upInSensor()) < 1.0);
  CHECK(r.ground.offset == Approx(0.8).margin(0.005));  // the eye is 0.8 m above the floor
  CHECK(r.ground.rms < 0.004);
  CHECK(r.up.isApprox(r.ground.normal));
  // Every inlier is a floor pixel, and nearly every floor pixel is an inlier.
  int floor_pixels = 0, wrong = 0;
  for (int h : scene.hit) floor_pixels += h == 0;
  for (int i : r.ground.inliers) wrong += scene.hit[i] != 0;
  CHECK(wrong < 0.002 * r.ground.inliers.size());
  CHECK(r.ground.inlier_count > 0.97 * floor_pixels);
}

TEST_CASE("without normals the plane finder still finds the floor", "[lowlevel]") {
  auto scene = fclass::test::boxOnFloor();
  const fclass::Scan scan = scene.render();
  const auto ranges = fclass::pointRanges(scan);
  const auto ground = fclass::findSupportPlane(scan, ranges, nullptr, LowLevelOptions{});
  REQUIRE(ground.found);
  CHECK(degrees(ground.normal, scene.upInSensor()) < 1.0);
}

TEST_CASE("a box top is not a support plane: nothing stands on it", "[lowlevel]") {
  // Only the box, no floor, no --up: the largest plane is a face with the rest of the
  // box below it, so the ground is assumed along expected_up through the lowest points.
  auto scene = fclass::test::boxOnFloor();
  scene.ground = false;
  const fclass::Scan scan = scene.render();
  const auto r = fclass::runLowLevel(scan, LowLevelOptions{});
  CHECK_FALSE(r.ground.found);
  CHECK(r.ground.source == UpSource::kAssumed);
  CHECK(r.ground.normal.isApprox(Eigen::Vector3d(0, -1, 0)));
  CHECK(r.ground.inliers.empty());
}

TEST_CASE("a given up without a visible plane: synthetic ground through the lowest points",
          "[lowlevel]") {
  auto scene = fclass::test::boxOnFloor();
  scene.ground = false;
  const fclass::Scan scan = scene.render();
  LowLevelOptions opt;
  opt.up = scene.upInSensor() * 3.0;  // need not be unit
  const auto r = fclass::runLowLevel(scan, opt);
  CHECK_FALSE(r.ground.found);
  CHECK(r.ground.source == UpSource::kGiven);
  CHECK(degrees(r.ground.normal, scene.upInSensor()) < 1e-6);
  // The box bottom (z = 0) is 0.8 m below the eye: the lowest visible points of the
  // front face are close to it.
  CHECK(r.ground.offset == Approx(0.8).margin(0.01));
  CHECK(r.object_indices.size() >= 0.99 * scan.validCount());
}

TEST_CASE("a given up with a visible floor uses the floor", "[lowlevel]") {
  auto scene = fclass::test::boxOnFloor();
  const fclass::Scan scan = scene.render();
  LowLevelOptions opt;
  opt.up = scene.upInSensor();
  const auto r = fclass::runLowLevel(scan, opt);
  CHECK(r.ground.found);
  CHECK(r.ground.source == UpSource::kGivenPlane);
  CHECK(degrees(r.ground.normal, scene.upInSensor()) < 1.0);
  // An up 40° off excludes the floor.
  opt.up = Eigen::AngleAxisd(40 * M_PI / 180, Eigen::Vector3d::UnitX()) * scene.upInSensor();
  const auto off = fclass::runLowLevel(scan, opt);
  CHECK(off.ground.source == UpSource::kGiven);
}

TEST_CASE("the support plane is deterministic", "[lowlevel]") {
  auto scene = fclass::test::boxOnFloor();
  const fclass::Scan scan = scene.render();
  const auto a = fclass::runLowLevel(scan, LowLevelOptions{});
  const auto b = fclass::runLowLevel(scan, LowLevelOptions{});
  CHECK(a.ground.normal == b.ground.normal);
  CHECK(a.ground.offset == b.ground.offset);
  CHECK(a.ground.inliers == b.ground.inliers);
  CHECK(a.region_of == b.region_of);
  REQUIRE(a.graph.size() == b.graph.size());
  for (std::size_t k = 0; k < a.graph.size(); ++k) {
    CHECK(a.graph[k].a == b.graph[k].a);
    CHECK(a.graph[k].b == b.graph[k].b);
    CHECK(a.graph[k].connection == b.graph[k].connection);
    CHECK(a.graph[k].boundary_length == b.graph[k].boundary_length);
  }
}

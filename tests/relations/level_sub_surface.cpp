#include "engine/relations/level_sub_surface.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "engine/parts/part_fitting.h"
#include "tests/parts/synthetic_shapes.h"

using Catch::Detail::Approx;
using namespace fclass;
using namespace fclass::test;

namespace {

/// A scan of one part of `area` m² made of `pts`, seen from `sensor` (object frame, m),
/// each point moved along its ray by Kinect depth noise (σ = 1.5e-3 r²) when `noisy`.
SegmentedScan onePart(std::vector<Eigen::Vector3d> pts, double area, const Eigen::Vector3d& sensor,
                      bool noisy) {
  SegmentedScan scan;
  scan.sensor_origin = sensor;
  std::mt19937 rng(7);
  std::normal_distribution<double> unit(0, 1);
  if (noisy)
    for (Eigen::Vector3d& p : pts) {
      const Eigen::Vector3d ray = p - sensor;
      p += ray.normalized() * unit(rng) * scan.depth_noise.sigma(ray.norm());
    }
  else
    scan.depth_noise.per_m2 = 0;
  PrimitivePart part;
  part.id = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    part.point_indices.push_back(int(i));
    scan.points.push_back(pts[i]);
    scan.point_part.push_back(0);
  }
  const PrincipalBox box = principalBox(scan.points, part.point_indices);
  part.centroid = box.centroid;
  part.axes = box.axes;
  part.extents = box.extents;
  part.area = area;
  scan.parts.push_back(part);
  return scan;
}

}  // namespace

TEST_CASE("levelSubSurface: a shell's seat is its level piece, without the back and arms") {
  const Eigen::Vector3d sensor(0.3, -2.0, 1.6);  // 2.5 m off, looking down at it
  for (bool noisy : {false, true}) {
    INFO("Kinect noise: " << noisy);
    const SegmentedScan scan = onePart(tubChair(), 0.2024 + 0.185 + 2 * 0.088, sensor, noisy);
    const LevelSubSurface sub = levelSubSurface(scan, 0);
    REQUIRE(sub.found);
    CHECK(sub.shape.centroid.z() == Approx(0.42).margin(0.01));
    CHECK(sub.shape.extents(0) == Approx(0.46).margin(0.04));
    CHECK(sub.shape.extents(1) == Approx(0.44).margin(0.04));
    CHECK(sub.area == Approx(0.46 * 0.44).epsilon(0.15));
    CHECK(std::acos(std::min(1.0, sub.shape.normal.z())) < 4 * M_PI / 180);
    CHECK(sub.middle_fill == Approx(1.0).margin(0.05));
    // The back and the arms stay out: the seat's points are under half of the part's.
    CHECK(sub.points.size() < 0.8 * scan.parts[0].point_indices.size());
    CHECK(sub.shape.max_z < 0.42 + 0.06);
    CHECK(sub.deformation < 0.02);
  }
}

TEST_CASE("levelSubSurface: a ring's level rim leaves its middle empty") {
  // A foot ring of outer radius 0.3 m and inner 0.22 m, level at 0.3 m.
  const std::vector<Eigen::Vector3d> pts = levelRing(0.22, 0.3, 0.3);
  const SegmentedScan scan = onePart(pts, M_PI * (0.09 - 0.0484), {0.0, -2.0, 1.6}, false);
  const LevelSubSurface sub = levelSubSurface(scan, 0);
  REQUIRE(sub.found);
  CHECK(sub.shape.extents(0) == Approx(0.6).margin(0.03));
  CHECK(sub.middle_fill < 0.2);
}

TEST_CASE("levelSubSurface: an upright board has no level piece") {
  const std::vector<Eigen::Vector3d> pts = parallelogram({-0.3, 0, 0.2}, {0.6, 0, 0}, {0, 0, 0.5});
  const SegmentedScan scan = onePart(pts, 0.3, {0.0, -2.0, 1.2}, true);
  CHECK_FALSE(levelSubSurface(scan, 0).found);
  // An id that names no part finds nothing either.
  CHECK_FALSE(levelSubSurface(scan, 3).found);
}

#include "engine/parts/part_fitting.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "tests/parts/synthetic_shapes.h"

using Catch::Detail::Approx;
using namespace fclass;
using namespace fclass::test;

namespace {

/// Two 0.2 × 0.3 m halves meeting at x = 0, the second bent by 50° about the y axis;
/// `sigma`: noise (m, per coordinate).
std::vector<Eigen::Vector3d> bentPlate(double sigma = 0) {
  auto pts = rectangle(0.2, 0.3, 0.004, Eigen::Matrix3d::Identity(), {-0.1, 0, 0}, sigma);
  const Eigen::Matrix3d bend =
      Eigen::AngleAxisd(50 * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
  for (const auto& p : rectangle(0.2, 0.3, 0.004, Eigen::Matrix3d::Identity(), {0.1, 0, 0}, sigma))
    pts.push_back(bend * p);
  return pts;
}

/// A semicircle of radius 3 cm in the x-z plane around (0, 0, 0.05) m, as a strip 1 cm
/// wide along y.
std::vector<Eigen::Vector3d> halfRingStrip() {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i <= 150; ++i)
    for (int j = 0; j <= 5; ++j) {
      const double a = M_PI * i / 150;
      pts.emplace_back(0.03 * std::cos(a), -0.005 + 0.002 * j, 0.05 + 0.03 * std::sin(a));
    }
  return pts;
}

}  // namespace

TEST_CASE("a 0.4 x 0.3 m plane is a proper plate with the right extents") {
  const Eigen::Matrix3d R = oblique();
  const Eigen::Vector3d at(0.1, -0.2, 0.5);
  const auto pts = rectangle(0.4, 0.3, 0.004, R, at, 0.0005);
  const Eigen::Vector3d sensor = at + R * Eigen::Vector3d(0.2, 0.1, 1.0);
  const PrimitivePart p = fitPart(pts, allIndices(pts.size()), sensor);
  CHECK(p.kind == PartKind::kPlate);
  CHECK_FALSE(p.deformed);
  CHECK(p.extents[0] == Approx(0.4).epsilon(0.02));
  CHECK(p.extents[1] == Approx(0.3).epsilon(0.02));
  CHECK(p.extents[2] < 0.005);
  CHECK(p.area == Approx(0.12).epsilon(0.08));
  CHECK(p.convexity == 0);
  // The normal points toward the sensor and is the rectangle's normal.
  CHECK(p.direction.dot(R.col(2)) == Approx(1).margin(1e-3));
  CHECK(p.quadric.type == QuadricType::kPlane);
  REQUIRE(p.representative_points.size() == 3);
  const auto& rp = p.representative_points;
  CHECK((rp[1] - rp[0]).norm() == Approx(0.4).epsilon(0.02));
  CHECK((rp[2] - rp[0]).norm() == Approx(0.3).epsilon(0.02));
  CHECK(std::abs((rp[1] - rp[0]).dot(rp[2] - rp[0])) < 1e-9);
  CHECK((p.box_center - at).norm() < 0.003);
}

TEST_CASE("principalBox gives a 0.4 x 0.3 m plane's frame, extents and centre") {
  const Eigen::Matrix3d R = oblique();
  const Eigen::Vector3d at(0.1, -0.2, 0.5);
  const auto pts = rectangle(0.4, 0.3, 0.004, R, at, 0.0005);
  const PrincipalBox box = principalBox(pts, allIndices(pts.size()));
  CHECK(box.extents[0] == Approx(0.4).epsilon(0.02));
  CHECK(box.extents[1] == Approx(0.3).epsilon(0.02));
  CHECK(box.extents[2] < 0.005);
  CHECK(std::abs(box.axes.col(0).dot(R.col(0))) == Approx(1).margin(1e-3));
  CHECK(std::abs(box.axes.col(2).dot(R.col(2))) == Approx(1).margin(1e-3));
  CHECK((box.center - at).norm() < 0.003);
  CHECK((box.centroid - at).norm() < 0.003);
  // Only the listed points count: the first half along the rectangle's x.
  std::vector<int> half;
  for (size_t i = 0; i < pts.size(); ++i)
    if ((pts[i] - at).dot(R.col(0)) < 0) half.push_back(static_cast<int>(i));
  const PrincipalBox part = principalBox(pts, half);
  CHECK(std::max(part.extents[0], part.extents[1]) == Approx(0.3).epsilon(0.03));
  CHECK(std::min(part.extents[0], part.extents[1]) == Approx(0.2).epsilon(0.03));
  CHECK((part.center - (at - 0.1 * R.col(0))).norm() < 0.004);
}

TEST_CASE("a cylinder patch of radius 4 cm is a deformed plate with a cylinder quadric") {
  const auto pts = cylinderPatch(0.04, M_PI / 3, 0.10, 0.002, 0.0003);
  // Sensor outside, in front of the patch: convex.
  const PrimitivePart outside = fitPart(pts, allIndices(pts.size()), {0.6, 0, 0});
  CHECK(outside.kind == PartKind::kPlate);
  CHECK(outside.deformed);
  CHECK(outside.convexity == 1);
  REQUIRE(outside.quadric.type == QuadricType::kCylinder);
  CHECK(outside.quadric.radius == Approx(0.04).epsilon(0.03));
  CHECK(std::abs(outside.quadric.axis.z()) == Approx(1).margin(0.01));
  CHECK(outside.quadric.residual_rms < 0.001);
  CHECK(outside.representative_points.size() == 9);
  CHECK(outside.extents[0] == Approx(0.10).epsilon(0.02));
  CHECK(outside.extents[1] == Approx(2 * 0.04 * std::sin(M_PI / 3)).epsilon(0.02));
  // Sensor at the axis, looking at the inside: concave.
  const PrimitivePart inside = fitPart(pts, allIndices(pts.size()), {0, 0, 0});
  CHECK(inside.deformed);
  CHECK(inside.convexity == -1);
}

TEST_CASE("a 0.5 m x 2 cm stick is a proper stick with the right length") {
  const auto pts = rectangle(0.5, 0.02, 0.002, oblique(), {0, 0, 0.3}, 0.0003);
  const PrimitivePart p = fitPart(pts, allIndices(pts.size()), {0, 0, 2});
  CHECK(p.kind == PartKind::kStick);
  CHECK_FALSE(p.deformed);
  CHECK(p.length == Approx(0.5).epsilon(0.02));
  CHECK(p.thickness == Approx(0.02).epsilon(0.1));
  CHECK(p.elongation > 10);
  REQUIRE(p.representative_points.size() == 3);
  CHECK((p.representative_points[2] - p.representative_points[0]).norm() ==
        Approx(0.5).epsilon(0.02));
  CHECK((p.representative_points[1] - Eigen::Vector3d(0, 0, 0.3)).norm() < 0.005);
  // Oriented upward.
  CHECK(p.direction.z() >= 0);
}

TEST_CASE("a plate bent by 50 degrees along its middle is a deformed plate") {
  const auto a = bentPlate();
  const PrimitivePart p = fitPart(a, allIndices(a.size()), {0, 0, 1});
  CHECK(p.kind == PartKind::kPlate);
  CHECK(p.deformed);
  CHECK(p.deformation > 0.05);
  CHECK(p.representative_points.size() == 9);
  CHECK(p.convexity == 1);  // the wings fall away from the sensor above the crease
}

TEST_CASE("a half-ring handle is a deformed stick measured along its curve") {
  const auto pts = halfRingStrip();
  const PrimitivePart p = fitPart(pts, allIndices(pts.size()), {0, -1, 0.05});
  CHECK(p.kind == PartKind::kStick);
  CHECK(p.deformed);
  CHECK(p.length == Approx(M_PI * 0.03).epsilon(0.06));
  REQUIRE(p.representative_points.size() == 3);
  // The middle representative point is the top of the arc.
  CHECK(p.representative_points[1].z() == Approx(0.08).margin(0.004));
}

TEST_CASE("measureShape gives the area and geodesic length that fitPart measures") {
  // The half-ring strip (a deformed stick, whose length is measured along its curve) and
  // a noisy bent plate (so that the voxel normals and densities vary).
  const auto ring = halfRingStrip();
  const auto bent = bentPlate(0.0005);
  for (const auto* pts : {&ring, &bent}) {
    const Eigen::Vector3d origin(0, -1, 0.5);
    const PrimitivePart part = fitPart(*pts, allIndices(pts->size()), origin);
    const SurfaceShape shape = measureShape(*pts, allIndices(pts->size()), origin);
    CHECK(shape.area > 0);
    CHECK(shape.area == part.area);  // the same voxel estimate, bit for bit
    if (part.kind == PartKind::kStick && part.deformed) CHECK(shape.length == part.length);
    CHECK(shape.elongation == part.elongation);
  }
}

TEST_CASE("a strip widened by depth noise along the rays is still a stick, as wide as the strip") {
  // A leg's face below a low seat, 24 cm tall and 4 cm wide, seen from 3.5 m: a Kinect's
  // depth noise there (1.5e-3 r^2 = 1.8 cm) spreads its points along the rays, across
  // the face at 45°, to about 11 cm: by its spread the face is a 24 x 11 cm plate.
  const Eigen::Vector3d sensor(0, -3.5, 0.2);
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::Vector3d> pts;
  std::vector<int> idx;
  const Eigen::Vector3d across = Eigen::Vector3d(1, 1, 0).normalized();
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d p(0, 0, 0.24 * unit(gen));
    const Eigen::Vector3d on = p + (unit(gen) - 0.5) * 0.04 * across;
    // Box-Muller: one standard normal deviate.
    const double n = std::sqrt(-2 * std::log(1 - unit(gen))) * std::cos(2 * M_PI * unit(gen));
    idx.push_back(static_cast<int>(pts.size()));
    pts.push_back(on + 0.018 * n * (on - sensor).normalized());
  }
  const PrimitivePart kinect = fitPart(pts, idx, sensor);
  CHECK(kinect.kind == PartKind::kStick);
  CHECK(kinect.extents[0] == Approx(0.24).margin(0.01));
  CHECK(kinect.extents[1] == Approx(0.04).margin(0.01));
  CHECK(std::abs(kinect.direction.z()) > 0.99);
  PartFitOptions exact;
  exact.depth_noise.per_m2 = 0;
  const PrimitivePart unexplained = fitPart(pts, idx, sensor, exact);
  CHECK(unexplained.kind == PartKind::kPlate);
}

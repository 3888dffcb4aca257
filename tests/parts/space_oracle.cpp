#include "engine/parts/space_oracle.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

using Catch::Detail::Approx;
using namespace fclass;

namespace {

// 160×120 pinhole grid (fx = fy = 150, cx = 80, cy = 60): a wall at z = 1 m, a square
// occluder at z = 0.6 m over pixels u, v in [60, 100) × [40, 80), and a hole of
// 10×10 pixels at u, v in [10, 20).
Scan wallScan() {
  Scan s;
  s.width = 160;
  s.height = 120;
  s.points.resize(160 * 120);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < 120; ++v)
    for (int u = 0; u < 160; ++u) {
      float z = 1.0f;
      if (u >= 60 && u < 100 && v >= 40 && v < 80) z = 0.6f;
      Eigen::Vector3f p((u - 80) * z / 150.f, (v - 60) * z / 150.f, z);
      if (u >= 10 && u < 20 && v >= 10 && v < 20) p = Eigen::Vector3f(nan, nan, nan);
      s.points[v * 160 + u] = p;
    }
  return s;
}

// The object frame used by the tests: rotated and shifted away from the sensor frame.
Eigen::Isometry3d toObject() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.3, -0.1, 0.25);
  return T;
}

// A sensor-frame point on the ray of pixel (u, v) at depth z.
Eigen::Vector3d ray(double u, double v, double z) {
  return {(u - 80) * z / 150, (v - 60) * z / 150, z};
}

}  // namespace

TEST_CASE("pinhole intrinsics are recovered from the organized grid") {
  const SpaceOracle o(wallScan(), toObject());
  REQUIRE(o.mode() == SpaceOracleMode::kPinhole);
  CHECK(o.intrinsics().fx == Approx(150).epsilon(1e-4));
  CHECK(o.intrinsics().fy == Approx(150).epsilon(1e-4));
  CHECK(o.intrinsics().cx == Approx(80).margin(1e-3));
  CHECK(o.intrinsics().cy == Approx(60).margin(1e-3));
  CHECK(o.intrinsics().rms_px < 0.01);
}

TEST_CASE("space is free before a surface, occupied on it, unknown behind it") {
  const Eigen::Isometry3d T = toObject();
  const SpaceOracle o(wallScan(), T);
  CHECK(o.query(T * ray(30, 100, 0.5)) == SpaceState::kFree);
  CHECK(o.query(T * ray(30, 100, 1.0)) == SpaceState::kOccupied);
  CHECK(o.query(T * ray(30, 100, 1.004)) == SpaceState::kOccupied);  // within the noise band
  CHECK(o.query(T * ray(30, 100, 1.2)) == SpaceState::kUnknown);     // behind the wall
  // Behind the occluder but in front of the wall: the sensor could not see there.
  CHECK(o.query(T * ray(80, 60, 0.8)) == SpaceState::kUnknown);
  CHECK(o.query(T * ray(80, 60, 0.4)) == SpaceState::kFree);
  CHECK(o.query(T * ray(80, 60, 0.6)) == SpaceState::kOccupied);
  // In the hole (no return) and outside the field of view: unknown, never free.
  CHECK(o.query(T * ray(15, 15, 0.5)) == SpaceState::kUnknown);
  CHECK(o.query(T * ray(-40, 60, 0.5)) == SpaceState::kUnknown);
  CHECK(o.query(T * Eigen::Vector3d(0, 0, -0.5)) == SpaceState::kUnknown);  // behind the sensor
}

TEST_CASE("volume census counts free, occupied and unknown samples") {
  const Eigen::Isometry3d T = toObject();
  const SpaceOracle o(wallScan(), T);
  const Eigen::Matrix3d R = T.linear();
  // A 4 cm cube at depth 0.3 m in front of the wall's lower part: all free.
  const SpaceCensus free_box = o.censusBox(T * ray(30, 100, 0.3), R, {0.04, 0.04, 0.04}, 0.01);
  CHECK(free_box.total() == 64);
  CHECK(free_box.free == 64);
  // A box straddling the occluder's depth, extending behind it: free in front, some
  // occupied at its surface, unknown behind.
  const SpaceCensus mixed = o.censusBox(T * ray(80, 60, 0.6), R, {0.04, 0.04, 0.2}, 0.01);
  CHECK(mixed.total() == 4 * 4 * 20);
  CHECK(mixed.free == 4 * 4 * 9);
  CHECK(mixed.occupied == 4 * 4 * 2);
  CHECK(mixed.unknown == 4 * 4 * 9);
  CHECK(mixed.freeFraction() == Approx(9.0 / 20));
  // A cylinder in front of the wall (axis along the view ray): all free.
  const SpaceCensus cyl =
      o.censusCylinder(T * ray(30, 100, 0.2), R * Eigen::Vector3d::UnitZ(), 0.02, 0.1, 0.01);
  CHECK(cyl.total() > 0);
  CHECK(cyl.free == cyl.total());
}

TEST_CASE("unorganized scans use the angular grid with the same answers") {
  Scan s = wallScan();
  Scan u;
  for (const auto& p : s.points)
    if (!Scan::isHole(p)) u.points.push_back(p);
  u.width = static_cast<int>(u.points.size());
  u.height = 1;
  const Eigen::Isometry3d T = toObject();
  const SpaceOracle o(u, T);
  REQUIRE(o.mode() == SpaceOracleMode::kAngular);
  CHECK(o.query(T * ray(30, 100, 0.5)) == SpaceState::kFree);
  CHECK(o.query(T * ray(30, 100, 1.0)) == SpaceState::kOccupied);
  CHECK(o.query(T * ray(30, 100, 1.2)) == SpaceState::kUnknown);
  CHECK(o.query(T * ray(80, 60, 0.8)) == SpaceState::kUnknown);
  CHECK(o.query(T * ray(15, 15, 0.5)) == SpaceState::kUnknown);  // the hole stays unknown
  CHECK(o.query(T * ray(-40, 60, 0.5)) == SpaceState::kUnknown);
}

TEST_CASE("an empty scan knows nothing") {
  Scan s;
  s.width = 2;
  s.height = 1;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  s.points = {Eigen::Vector3f(nan, nan, nan), Eigen::Vector3f(nan, nan, nan)};
  const SpaceOracle o(s, Eigen::Isometry3d::Identity());
  CHECK(o.mode() == SpaceOracleMode::kEmpty);
  CHECK(o.query({0, 0, 1}) == SpaceState::kUnknown);
  CHECK(std::string(spaceStateName(SpaceState::kFree)) == "free");
}

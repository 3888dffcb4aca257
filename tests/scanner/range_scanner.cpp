#include "engine/scanner/range_scanner.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "engine/core/error.h"
#include "tests/scanner/test_meshes.h"

namespace {

// A sensor small enough to keep tests fast, Kinect intrinsics scaled to 160x120.
fclass::SensorOptions smallKinect() {
  fclass::SensorOptions s;
  s.width = 160;
  s.height = 120;
  s.fx = s.fy = 525.0 / 4;
  s.cx = 79.5;
  s.cy = 59.5;
  return s;
}

}  // namespace

TEST_CASE("a noiseless scan of a box gives exact depths on its front face") {
  fclass::TriangleMesh m;
  fclass::test::addBox(m, {-0.5, -0.4, 2.0}, {0.5, 0.4, 2.5}, "box");
  const fclass::RayCaster caster(m);
  const fclass::SensorOptions s = smallKinect().noiseless();
  const fclass::Scan scan = fclass::scanScene(caster, fclass::CameraPose{}, s, 1, false);
  REQUIRE(scan.width == 160);
  REQUIRE(scan.height == 120);
  REQUIRE(scan.organized());
  CHECK(scan.labels.empty());
  int on_face = 0, holes = 0;
  for (int v = 0; v < s.height; ++v) {
    for (int u = 0; u < s.width; ++u) {
      const Eigen::Vector3f& p = scan.points[static_cast<size_t>(v) * s.width + u];
      const double x = (u - s.cx) / s.fx * 2.0, y = (v - s.cy) / s.fy * 2.0;
      if (std::abs(x) < 0.49 && std::abs(y) < 0.39) {
        REQUIRE_FALSE(fclass::Scan::isHole(p));
        CHECK(std::abs(p.z() - 2.0) < 1e-6);
        CHECK(std::abs(p.x() - x) < 1e-6);
        CHECK(std::abs(p.y() - y) < 1e-6);
        ++on_face;
      } else if (std::abs(x) > 0.51 || std::abs(y) > 0.41) {
        CHECK(fclass::Scan::isHole(p));
        ++holes;
      }
    }
  }
  CHECK(on_face > 3000);
  CHECK(holes > 5000);
}

TEST_CASE("a noiseless scan of a cylinder matches the analytic depth") {
  const double r = 0.25, cz = 1.5;
  fclass::TriangleMesh m;
  fclass::test::addCylinderAlongY(m, 0.0, cz, r, -0.3, 0.3, 4096, "cylinder");
  const fclass::RayCaster caster(m);
  const fclass::SensorOptions s = smallKinect().noiseless();
  const fclass::Scan scan = fclass::scanScene(caster, fclass::CameraPose{}, s, 1, false);
  int checked = 0;
  for (int v = 0; v < s.height; ++v) {
    for (int u = 0; u < s.width; ++u) {
      const Eigen::Vector3d d = s.rayDirection(u, v);
      const double a = d.x() * d.x() + d.z() * d.z(), b = -2.0 * d.z() * cz, c = cz * cz - r * r;
      const double disc = b * b - 4 * a * c;
      if (disc <= 0) continue;
      const double t = (-b - std::sqrt(disc)) / (2 * a);
      const Eigen::Vector3d hit = t * d;
      if (std::abs(hit.x()) > 0.8 * r || std::abs(hit.y()) > 0.28) continue;
      const Eigen::Vector3f& p = scan.points[static_cast<size_t>(v) * s.width + u];
      REQUIRE_FALSE(fclass::Scan::isHole(p));
      CHECK(std::abs(p.z() - hit.z()) < 1e-6);
      ++checked;
    }
  }
  CHECK(checked > 300);
}

TEST_CASE("Kinect noise at 2 m has a sample sigma within 10% of 6 mm") {
  fclass::TriangleMesh wall;
  fclass::test::addBox(wall, {-5, -5, 2.0}, {5, 5, 2.1}, "wall");
  const fclass::RayCaster caster(wall);
  const fclass::SensorOptions s = fclass::sensorOptions("kinect");
  const fclass::Scan scan = fclass::scanScene(caster, fclass::CameraPose{}, s, 1234, false);
  double sum = 0, sum2 = 0;
  size_t n = 0;
  for (const auto& p : scan.points) {
    if (fclass::Scan::isHole(p)) continue;
    sum += p.z();
    sum2 += static_cast<double>(p.z()) * p.z();
    ++n;
    // 1 mm quantization of the depth.
    CHECK(std::abs(p.z() * 1000.0 - std::round(p.z() * 1000.0)) < 1e-3);
  }
  const double mean = sum / n;
  const double sigma = std::sqrt(sum2 / n - mean * mean);
  CHECK(mean == Approx(2.0).margin(2e-4));
  CHECK(sigma == Approx(6e-3).epsilon(0.1));
  CHECK(sigma == Approx(std::sqrt(36e-6 + 1e-6 / 12)).epsilon(0.02));
  // 0.5 % dropouts.
  const double dropped = 1.0 - static_cast<double>(n) / scan.points.size();
  CHECK(dropped == Approx(0.005).margin(0.001));
}

TEST_CASE("surfaces seen past the grazing angle give no return") {
  fclass::SensorOptions s = smallKinect().noiseless();
  s.max_incidence_deg = 60.0;
  fclass::TriangleMesh floor;  // the plane y = 0.5 (below the sensor), seen at grazing angles
  const std::int32_t part = floor.partId("floor");
  const int a = floor.addVertex({-10, 0.5, 0.1}), b = floor.addVertex({10, 0.5, 0.1});
  const int c = floor.addVertex({10, 0.5, 50}), d = floor.addVertex({-10, 0.5, 50});
  floor.addTriangle(a, b, c, part);
  floor.addTriangle(a, c, d, part);
  const fclass::RayCaster caster(floor);
  s.max_range_m = 100;
  const fclass::Scan scan = fclass::scanScene(caster, fclass::CameraPose{}, s, 1, true);
  for (int v = s.height / 2 + 1; v < s.height; ++v) {
    const Eigen::Vector3d dir = s.rayDirection(s.width / 2, v);
    const double incidence = std::acos(dir.y()) * 180.0 / M_PI;  // angle to the normal (0,1,0)
    const auto& p = scan.points[static_cast<size_t>(v) * s.width + s.width / 2];
    INFO("row " << v << " incidence " << incidence);
    if (incidence > 60.5) CHECK(fclass::Scan::isHole(p));
    if (incidence < 59.5) CHECK_FALSE(fclass::Scan::isHole(p));
  }
}

TEST_CASE("labels carry the part each ray hit and -1 for holes") {
  fclass::TriangleMesh m;
  fclass::test::addBox(m, {-0.3, -0.3, 0}, {0.3, 0.3, 0.4}, "seat");
  fclass::test::addBox(m, {-0.3, 0.25, 0.4}, {0.3, 0.3, 1.0}, "back");
  fclass::FloorScanSetup setup;
  setup.sensor = smallKinect().noiseless();
  setup.labels = true;
  setup.azimuth_deg = -90;  // looking from -y towards +y: the back is behind the seat
  setup.elevation_deg = 20;
  setup.fit_fraction = 0.7;
  const fclass::FloorScan fs = fclass::scanOnFloor(m, setup);
  REQUIRE(fs.part_names == std::vector<std::string>{"seat", "back", "floor"});
  REQUIRE(fs.scan.labels.size() == fs.scan.points.size());
  int counts[3] = {0, 0, 0};
  for (size_t i = 0; i < fs.scan.points.size(); ++i) {
    const auto& p = fs.scan.points[i];
    const std::int32_t label = fs.scan.labels[i];
    if (fclass::Scan::isHole(p)) {
      CHECK(label == -1);
      continue;
    }
    REQUIRE(label >= 0);
    REQUIRE(label <= 2);
    ++counts[label];
    // Back to the world frame: the label must agree with where the point is.
    const Eigen::Vector3d w = fs.pose.rotation * p.cast<double>() + fs.pose.position;
    if (label == 2) CHECK(std::abs(w.z()) < 1e-5);
    if (label == 0) CHECK(w.z() < 0.4 + 1e-5);
    if (label == 1) CHECK(w.y() > 0.25 - 1e-5);
  }
  CHECK(counts[0] > 100);
  CHECK(counts[1] > 100);
  CHECK(counts[2] > 1000);
}

TEST_CASE("the same seed gives the same scan and another seed a different one") {
  fclass::TriangleMesh m;
  fclass::test::addBox(m, {-0.2, -0.2, 0}, {0.2, 0.2, 0.5}, "box");
  fclass::FloorScanSetup setup;
  setup.sensor = smallKinect();
  setup.seed = 99;
  const auto a = fclass::scanOnFloor(m, setup).scan;
  const auto b = fclass::scanOnFloor(m, setup).scan;
  setup.seed = 100;
  const auto c = fclass::scanOnFloor(m, setup).scan;
  size_t same_ab = 0, same_ac = 0;
  for (size_t i = 0; i < a.points.size(); ++i) {
    const bool hole = fclass::Scan::isHole(a.points[i]);
    same_ab += hole ? fclass::Scan::isHole(b.points[i]) : a.points[i] == b.points[i];
    same_ac += hole ? fclass::Scan::isHole(c.points[i]) : a.points[i] == c.points[i];
  }
  CHECK(same_ab == a.points.size());
  CHECK(same_ac < a.points.size() * 9 / 10);
}

TEST_CASE("invalid scan setups are input errors naming the field") {
  fclass::TriangleMesh m;
  fclass::test::addBox(m, {-0.2, -0.2, 0}, {0.2, 0.2, 0.5}, "box");
  fclass::FloorScanSetup setup;
  setup.elevation_deg = 95;
  CHECK_THROWS_WITH(fclass::scanOnFloor(m, setup),
                    "scan setup: elevation_deg = 95 must be in [-89, 89] degrees");
  setup = {};
  setup.fit_fraction = 0;
  CHECK_THROWS_WITH(fclass::scanOnFloor(m, setup),
                    "scan setup: fit_fraction = 0 must be in (0, 1]");
  setup = {};
  setup.sensor.width = -3;
  CHECK_THROWS_WITH(fclass::scanOnFloor(m, setup),
                    "scan setup: sensor.width = -3 must be in [1, 16384]");
  setup = {};
  setup.distance_m = 50.0;
  CHECK_THROWS_WITH(fclass::scanOnFloor(m, setup),
                    "scan setup: distance_m = 50 must be in (0, sensor max_range_m] m");
  CHECK_THROWS_AS(fclass::scanOnFloor(fclass::TriangleMesh{}, {}), fclass::InputError);
}

TEST_CASE("an explicit distance puts the sensor that far from the subject centre") {
  fclass::TriangleMesh m;
  fclass::test::addBox(m, {-0.2, -0.2, 0}, {0.2, 0.2, 0.5}, "box");
  fclass::FloorScanSetup setup;
  setup.sensor = smallKinect();
  setup.distance_m = 1.75;
  const auto fs = fclass::scanOnFloor(m, setup);
  CHECK(fs.distance_m == 1.75);
  CHECK((fs.pose.position - Eigen::Vector3d(0, 0, 0.25)).norm() == Approx(1.75));
  // The image centre looks at the box: the centre pixel's depth is below 1.75 m.
  const auto& centre = fs.scan.points[static_cast<size_t>(60) * 160 + 80];
  REQUIRE_FALSE(fclass::Scan::isHole(centre));
  CHECK(centre.z() < 1.75f);
  CHECK(centre.z() > 1.4f);
}

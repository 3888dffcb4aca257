#include "engine/lowlevel/object_frame.h"

#include <catch2/catch.hpp>

#include "engine/lowlevel/low_level.h"
#include "tests/lowlevel/scenes.h"

TEST_CASE("the object frame: origin on the plane under the centroid, z up", "[lowlevel]") {
  fclass::SupportPlane g;
  g.normal = Eigen::Vector3d(0, -1, 0);  // y down in the sensor frame: up is -y
  g.offset = 0.5;                        // the plane y = 0.5 (half a metre below the sensor)
  const auto f = fclass::makeObjectFrame(g, Eigen::Vector3d(0.1, 0.3, 2.0));
  CHECK(f.toObject(Eigen::Vector3d(0.1, 0.5, 2.0)).isZero(1e-12));  // origin
  CHECK(f.toObject(Eigen::Vector3d(0.1, 0.3, 2.0)).isApprox(Eigen::Vector3d(0, 0, 0.2)));
  CHECK(f.directionToObject(Eigen::Vector3d(1, 0, 0)).isApprox(Eigen::Vector3d(1, 0, 0)));
  CHECK(f.directionToObject(Eigen::Vector3d(0, -1, 0)).isApprox(Eigen::Vector3d(0, 0, 1)));
  CHECK(f.objectToSensor() * Eigen::Vector3d::Zero() == Eigen::Vector3d(0.1, 0.5, 2.0));
  CHECK(f.sensor_to_object.linear().determinant() == Approx(1.0));
}

TEST_CASE("the box's object frame: floor at z = 0, box top at 0.2 m", "[lowlevel]") {
  auto scene = fclass::test::boxOnFloor();
  const fclass::Scan scan = scene.render();
  const auto r = fclass::runLowLevel(scan, fclass::LowLevelOptions{});
  double top = -1;
  for (int i : r.object_indices) top = std::max(top, r.frame.toObject(scan.points[i]).z());
  CHECK(top == Approx(0.2).margin(0.01));
  // The origin is under the visible points' centroid, which is inside the footprint.
  const Eigen::Vector3d origin_world =
      scene.rotation() * r.frame.objectToSensor().translation() + scene.eye;
  CHECK(std::abs(origin_world.z()) < 0.005);
  CHECK(std::abs(origin_world.x()) < 0.01);
  CHECK(origin_world.y() > -0.06);
  CHECK(origin_world.y() < 0.05);
}

#include "engine/scanner/camera_pose.h"

#include <catch2/catch.hpp>

TEST_CASE("lookAt builds a right-handed frame with image rows pointing down") {
  const fclass::CameraPose p = fclass::lookAt({0, -2, 1}, {0, 0, 1});
  CHECK(p.rotation.col(2).isApprox(Eigen::Vector3d(0, 1, 0)));   // forward
  CHECK(p.rotation.col(0).isApprox(Eigen::Vector3d(1, 0, 0)));   // right
  CHECK(p.rotation.col(1).isApprox(Eigen::Vector3d(0, 0, -1)));  // down
  CHECK(p.rotation.determinant() == Approx(1.0));
  CHECK(p.toSensor({0, 0, 1}).isApprox(Eigen::Vector3d(0, 0, 2)));
  CHECK(p.toSensor({0.5, 0, 1.5}).isApprox(Eigen::Vector3d(0.5, -0.5, 2)));
  CHECK_THROWS_AS(fclass::lookAt({0, 0, 5}, {0, 0, 0}), std::invalid_argument);
}

TEST_CASE("orbitPose places the sensor by azimuth, elevation and distance") {
  const fclass::CameraPose p = fclass::orbitPose({1, 1, 0.5}, 90.0, 30.0, 2.0);
  CHECK(p.position.x() == Approx(1.0).margin(1e-12));
  CHECK(p.position.y() == Approx(1.0 + 2.0 * std::cos(M_PI / 6)));
  CHECK(p.position.z() == Approx(0.5 + 1.0));
  CHECK(p.toSensor({1, 1, 0.5}).isApprox(Eigen::Vector3d(0, 0, 2)));
}

TEST_CASE("fitDistance makes the box span the requested fraction of the image") {
  const fclass::SensorOptions s;
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-0.2, -0.2, 0), Eigen::Vector3d(0.2, 0.2, 0.8));
  for (double f : {0.3, 0.6, 0.9}) {
    const double d = fclass::fitDistance(box, 40.0, 25.0, s, f);
    const fclass::CameraPose p = fclass::orbitPose(box.center(), 40.0, 25.0, d);
    Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
    for (int k = 0; k < 8; ++k) {
      const auto px =
          s.project(p.toSensor(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k))));
      REQUIRE(px);
      lo = lo.cwiseMin(*px);
      hi = hi.cwiseMax(*px);
    }
    const double span = std::max((hi.x() - lo.x()) / s.width, (hi.y() - lo.y()) / s.height);
    CHECK(span == Approx(f).epsilon(1e-6));
  }
  CHECK(fclass::fitDistance(box, 0, 20, s, 0.3) > fclass::fitDistance(box, 0, 20, s, 0.6));
}

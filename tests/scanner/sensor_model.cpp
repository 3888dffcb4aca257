#include "engine/scanner/sensor_model.h"

#include <catch2/catch.hpp>

#include "engine/core/error.h"

TEST_CASE("the built-in sensors are registered by id with valid defaults") {
  const auto& reg = fclass::sensorModels();
  CHECK(reg.ids() == std::vector<std::string>{"kinect", "laser"});
  const fclass::SensorOptions k = fclass::sensorOptions("kinect");
  CHECK(k.width == 640);
  CHECK(k.height == 480);
  CHECK(k.fx == 525.0);
  CHECK(k.fy == 525.0);
  CHECK(k.noise_sigma_per_m2 == 1.5e-3);
  CHECK(k.quantization_m == 1e-3);
  CHECK(k.IsValid());
  const fclass::SensorOptions l = fclass::sensorOptions("laser");
  CHECK(l.projection == fclass::Projection::kAngularGrid);
  CHECK(l.noise_sigma_m + l.noise_sigma_per_m2 * 4 < k.noise_sigma_per_m2 * 4);
  CHECK(l.IsValid());
  try {
    fclass::sensorOptions("sonar");
    FAIL("no exception");
  } catch (const fclass::InputError& e) {
    CHECK(std::string(e.what()) == "unknown sensor 'sonar' (known: kinect, laser)");
  }
}

TEST_CASE("IsValid names the field, its value and the bound") {
  fclass::SensorOptions o;
  std::string why;
  o.width = 0;
  CHECK_FALSE(o.IsValid(&why));
  CHECK(why == "width = 0 must be in [1, 16384]");
  o = {};
  o.dropout_rate = 1.5;
  CHECK_FALSE(o.IsValid(&why));
  CHECK(why == "dropout_rate = 1.5 must be in [0, 1)");
  o = {};
  o.max_range_m = 0.05;
  CHECK_FALSE(o.IsValid(&why));
  CHECK(why == "max_range_m = 0.05 must be in (min_range_m, 10000] m");
  o = {};
  o.fx = -1;
  CHECK_FALSE(o.IsValid(nullptr));
}

TEST_CASE("ray directions and projection are inverse to each other") {
  for (const std::string id : {"kinect", "laser"}) {
    const fclass::SensorOptions s = fclass::sensorOptions(id);
    for (int u : {0, 17, s.width / 2, s.width - 1}) {
      for (int v : {0, 101, s.height - 1}) {
        const Eigen::Vector3d d = s.rayDirection(u, v);
        CHECK(d.norm() == Approx(1.0));
        const auto px = s.project(3.0 * d);
        REQUIRE(px);
        CHECK(px->x() == Approx(u).margin(1e-9));
        CHECK(px->y() == Approx(v).margin(1e-9));
      }
    }
    CHECK_FALSE(s.project({0, 0, -1}));
  }
  const fclass::SensorOptions k = fclass::sensorOptions("kinect");
  // Pixel (cx + fx, cy) looks 45 degrees to the right.
  const Eigen::Vector3d d = fclass::SensorOptions{}.rayDirection(0, 0);
  CHECK(d.x() == Approx(-319.5 / 525.0 * d.z()));
  CHECK(k.depthOf(Eigen::Vector3d(0.6, 0, 0.8), 5.0) == Approx(4.0));
  CHECK(fclass::sensorOptions("laser").depthOf(Eigen::Vector3d(0.6, 0, 0.8), 5.0) == 5.0);
  const auto quiet = k.noiseless();
  CHECK(quiet.noise_sigma_per_m2 == 0.0);
  CHECK(quiet.dropout_rate == 0.0);
  CHECK(quiet.quantization_m == 0.0);
  CHECK(quiet.max_incidence_deg == k.max_incidence_deg);
}

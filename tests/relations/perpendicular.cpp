// perpendicular, parallel and normals_perpendicular on plates and sticks.
#include "engine/relations/perpendicular.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "engine/relations/normals_perpendicular.h"
#include "engine/relations/parallel.h"
#include "tests/recognizers/scene_builder.h"

using Catch::Detail::Approx;
using namespace fclass;

TEST_CASE("perpendicular / parallel / normals_perpendicular: a seat, a back and a tilted plate") {
  test::SceneBuilder s;
  const int seat =
      s.plate({0, 0, 0.45}, Eigen::Vector3d::UnitX(), 0.4, Eigen::Vector3d::UnitY(), 0.4);
  const int back =
      s.plate({0, 0.2, 0.7}, Eigen::Vector3d::UnitX(), 0.4, Eigen::Vector3d::UnitZ(), 0.45);
  const double t = 30 * M_PI / 180;  // leaning 30 deg off vertical
  const int lean = s.plate({0, 0.3, 0.7}, Eigen::Vector3d::UnitX(), 0.4,
                           Eigen::Vector3d(0, std::sin(t), std::cos(t)), 0.45);
  const int leg = s.stick({0.1, 0.1, 0}, {0.1, 0.1, 0.44}, 0.03);
  ParamSet pp = ParamSet::defaults(perpendicularSpec().params);  // 20 deg
  const RelationImpl perp = perpendicularImpl();
  RelationResult r = perp.evaluate({s.scan, pp, {{seat}, {back}}});
  CHECK(r.holds);
  CHECK(r.value == Approx(M_PI / 2));
  CHECK(r.grade == Approx(1.0));
  r = perp.evaluate({s.scan, pp, {{seat}, {lean}}});
  CHECK_FALSE(r.holds);
  CHECK(r.reason == "directions at 60.0 deg (90 +- 20.0 deg)");
  // a stick's direction is its axis: a vertical leg is parallel to the seat's normal
  ParamSet par = ParamSet::defaults(parallelSpec().params);
  r = parallelImpl().evaluate({s.scan, par, {{seat}, {leg}}});
  CHECK(r.holds);
  CHECK(r.value == Approx(0.0).margin(1e-6));
  CHECK_FALSE(parallelImpl().evaluate({s.scan, par, {{seat}, {back}}}).holds);
  ParamSet np = ParamSet::defaults(normalsPerpendicularSpec().params);  // 1%
  CHECK(normalsPerpendicularImpl().evaluate({s.scan, np, {{seat}, {back}}}).holds);
  r = normalsPerpendicularImpl().evaluate({s.scan, np, {{seat}, {lean}}});
  CHECK_FALSE(r.holds);
  CHECK(r.reason == "normals at 60.0 deg (33.3% off 90 deg, at most 1.0%)");
}

TEST_CASE("parallel: a stick and a flat bar compare the lines they run along") {
  test::SceneBuilder s;
  // a flat grip 10 x 2.5 cm lying along x, and round grips along x and along y
  const int bar =
      s.plate({0, 0, 0.05}, Eigen::Vector3d::UnitX(), 0.1, Eigen::Vector3d::UnitY(), 0.025);
  const int along = s.stick({0.3, 0, 0.05}, {0.4, 0, 0.05}, 0.025);
  const int across = s.stick({0.3, 0.2, 0.05}, {0.3, 0.3, 0.05}, 0.025);
  const ParamSet par = ParamSet::defaults(parallelSpec().params);  // 15 deg
  RelationResult r = parallelImpl().evaluate({s.scan, par, {{bar}, {along}}});
  CHECK(r.holds);
  CHECK(r.value == Approx(0.0).margin(1e-6));
  r = parallelImpl().evaluate({s.scan, par, {{across}, {bar}}});
  CHECK_FALSE(r.holds);
  CHECK(r.reason == "directions at 90.0 deg (at most 15.0 deg)");
}

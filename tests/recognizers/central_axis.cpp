// central_axis: proper and deformed sticks, and a long cylindrical plate.
#include "engine/recognizers/central_axis.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "tests/recognizers/scene_builder.h"

using Catch::Detail::Approx;
using namespace fclass;
using fclass::test::SceneBuilder;

TEST_CASE("central_axis: straight and bent sticks under their own patterns") {
  const ComponentSpec spec = centralAxisSpec();
  ParamSet params = ParamSet::defaults(spec.params);
  Distribution tilt = Distribution::trapezoid(50 * M_PI / 180, 70 * M_PI / 180, M_PI / 2,
                                              91 * M_PI / 180, Dimension::kAngle);
  tilt.unit = "deg";
  test::setDistribution(params, "tilt", tilt);
  const DesignPattern bent = test::pattern("deformed_stick", "deformed_stick", 0.6, {});
  const DesignPattern straight = test::pattern("straight_stick", "straight_stick", 0.4, {});
  SceneBuilder s;
  const int level = s.stick({-0.3, 0, 0.1}, {0.3, 0, 0.1}, 0.05);
  const int curved = s.polyline({{-0.3, 0.5, 0.1}, {0, 0.5, 0.13}, {0.3, 0.5, 0.1}}, 0.05);
  s.part(curved).deformation = 0.05;
  const int upright = s.stick({1, 0, 0}, {1, 0, 0.5}, 0.03);
  CueSet none;
  RecognizerCall call{s.scan, params, {&bent, &straight}, none};
  const std::vector<Hypothesis> hs = centralAxisImpl().propose(call);
  REQUIRE(hs.size() == 3);
  CHECK(hs[0].primitives == std::vector<int>{curved});
  CHECK(hs[0].pattern == "deformed_stick");
  CHECK(hs[0].grade == Approx(1.0));
  CHECK(hs[1].primitives == std::vector<int>{level});
  CHECK(hs[1].pattern == "straight_stick");
  CHECK(hs[1].grade == Approx(std::sqrt(0.4 / 0.6)));
  CHECK(hs[2].primitives == std::vector<int>{upright});
  CHECK(hs[2].rejection == "tilt = 0.0 deg outside trapezoid[50, 70, 90, 91] deg");
  CHECK(centralAxisImpl().estimateCount(call) == Approx(3));
}

// container from the mid level's containers: with and without an aperture, and the
// require_aperture parameter.
#include "engine/recognizers/container.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "engine/recognizers/cue_ids.h"
#include "tests/recognizers/scene_builder.h"

using Catch::Detail::Approx;
using namespace fclass;
using fclass::test::SceneBuilder;

namespace {

struct Fixture {
  ComponentSpec spec = containerSpec();
  ParamSet params = ParamSet::defaults(spec.params);
  DesignPattern cyl, pair;
  std::vector<const DesignPattern*> patterns;
  Fixture() {
    test::setDistribution(params, "height",
                          Distribution::trapezoid(0.05, 0.07, 0.15, 0.2, Dimension::kLength));
    test::setDistribution(params, "diameter",
                          Distribution::trapezoid(0.05, 0.065, 0.12, 0.15, Dimension::kLength));
    test::setDistribution(
        params, "capacity",
        Distribution::trapezoid(80e-6, 150e-6, 600e-6, 1000e-6, Dimension::kVolume));
    cyl = test::pattern("cylinder", "cylindrical_part", 0.6, {});
    pair = test::pattern("convex_concave_pair", "convex_concave_pair", 0.4, {});
    patterns = {&cyl, &pair};
  }
  std::vector<Hypothesis> run(const SegmentedScan& scan) const {
    CueSet cues;
    RecognizerCall call{scan, params, patterns, cues};
    return containerImpl().propose(call);
  }
};

Container cup(std::vector<int> parts, bool open) {
  Container c;
  c.parts = std::move(parts);
  c.aperture_found = open;
  c.aperture_center = {0, 0, 0.1};
  c.aperture_normal = {0, 0, 1};
  c.aperture_radius = 0.037;
  c.height = 0.1;
  c.outer_radius = 0.04;
  c.capacity = M_PI * 0.037 * 0.037 * 0.095;
  return c;
}

}  // namespace

TEST_CASE("container: an open cylindrical part is a container") {
  Fixture f;
  SceneBuilder s;
  const int body = s.cylinder({0, 0, 0}, 0.04, 0.1);
  s.scan.containers.push_back(cup({body}, true));
  const std::vector<Hypothesis> hs = f.run(s.scan);
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].accepted());
  CHECK(hs[0].pattern == "cylinder");
  CHECK(hs[0].grade == Approx(1.0));
  CHECK(hs[0].measurements.at("diameter") == Approx(0.08));
  CHECK(hs[0].measurements.at("aperture_tilt") == Approx(0.0));
  REQUIRE(hs[0].cues_out.size() == 1);
  CHECK(hs[0].cues_out[0].id == cues::kAttachment);
  CHECK(hs[0].cues_out[0].parts == std::vector<int>{body});
}

TEST_CASE("container: a container without aperture is rejected unless no aperture is required") {
  Fixture f;
  SceneBuilder s;
  const int outer = s.cylinder({0, 0, 0}, 0.04, 0.1);
  const int inner = s.cylinder({0, 0, 0.005}, 0.036, 0.09);
  s.scan.containers.push_back(cup({outer, inner}, false));
  std::vector<Hypothesis> hs = f.run(s.scan);
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].pattern == "convex_concave_pair");
  CHECK(hs[0].grade == 0.0);
  CHECK(hs[0].rejection == "no aperture: the opening is closed or was not seen");
  test::setNumber(f.params, "require_aperture", 0);
  hs = f.run(s.scan);
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].accepted());
  CHECK(hs[0].grade == Approx(std::sqrt(0.4 / 0.6)));
}

TEST_CASE("container: an opening facing sideways and a wrong size grade low") {
  Fixture f;
  Distribution tilt = Distribution::gaussian(0, 20 * M_PI / 180, Dimension::kAngle);
  tilt.unit = "deg";
  test::setDistribution(f.params, "aperture_tilt", tilt);
  SceneBuilder s;
  const int body = s.cylinder({0, 0, 0}, 0.04, 0.1);
  Container c = cup({body}, true);
  c.aperture_normal = {1, 0, 0};
  s.scan.containers.push_back(c);
  std::vector<Hypothesis> hs = f.run(s.scan);
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].rejection == "aperture_tilt = 90.0 deg outside gaussian[0, 20] deg");
  s.scan.containers[0] = cup({body}, true);
  s.scan.containers[0].outer_radius = 0.2;
  hs = f.run(s.scan);
  CHECK(hs[0].rejection == "diameter = 0.400 m outside trapezoid[0.05, 0.065, 0.12, 0.15] m");
}

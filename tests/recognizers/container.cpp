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

TEST_CASE("container: a closed body is proposed only where no aperture is required") {
  Fixture f;
  test::setDistribution(f.params, "height",
                        Distribution::trapezoid(0.1, 0.15, 0.5, 0.7, Dimension::kLength));
  test::setDistribution(f.params, "diameter",
                        Distribution::trapezoid(0.15, 0.2, 0.6, 0.8, Dimension::kLength));
  test::setDistribution(f.params, "capacity",
                        Distribution::trapezoid(2e-3, 5e-3, 30e-3, 60e-3, Dimension::kVolume));
  const DesignPattern closed = test::pattern("closed_body", "closed_body", 0.15, {});
  f.patterns.push_back(&closed);
  SceneBuilder s;
  // A case 0.4 m wide, 0.12 m deep, 0.3 m high: its front face and its top, one blob.
  const int front = s.plate({0, -0.06, 0.15}, {1, 0, 0}, 0.4, {0, 0, 1}, 0.3);
  const int top = s.plate({0, 0, 0.3}, {1, 0, 0}, 0.4, {0, 1, 0}, 0.12);
  Blob blob;
  blob.id = 0;
  blob.parts = {front, top};
  s.scan.blobs.push_back(blob);
  CHECK(f.run(s.scan).empty());
  test::setNumber(f.params, "require_aperture", 0);
  const std::vector<Hypothesis> hs = f.run(s.scan);
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].pattern == "closed_body");
  CHECK(hs[0].primitives == std::vector<int>{front, top});
  CHECK(hs[0].accepted());
  CHECK(hs[0].measurements.at("height") == Approx(0.3));
  CHECK(hs[0].measurements.at("diameter") == Approx(0.4).margin(0.005));
  CHECK(hs[0].measurements.at("capacity") == Approx(0.4 * 0.12 * 0.3).margin(0.5e-3));
  REQUIRE(hs[0].cues_out.size() == 1);
  CHECK(hs[0].cues_out[0].point.z() == Approx(0.3));
  CHECK(hs[0].cues_out[0].direction == Eigen::Vector3d::UnitZ());
  // Without the blob, the flat front alone is no closed body: only a convex deformed
  // face (a bulging side) stands for one.
  s.scan.blobs.clear();
  CHECK(f.run(s.scan).empty());
}

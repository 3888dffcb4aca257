// off_ground_support: two similar wings sharing a normal, on opposite sides of an axis.
#include "engine/recognizers/off_ground_support.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "engine/recognizers/cue_ids.h"
#include "tests/recognizers/scene_builder.h"

using Catch::Detail::Approx;
using namespace fclass;
using fclass::test::SceneBuilder;

namespace {

struct Fixture {
  ComponentSpec spec = offGroundSupportSpec();
  ParamSet params = ParamSet::defaults(spec.params);
  DesignPattern pair = test::pattern("two_wings", "wing_pair", 1.0, {});
  std::vector<Hypothesis> run(const SegmentedScan& scan, const CueSet& cues) const {
    RecognizerCall call{scan, params, {&pair}, cues};
    return offGroundSupportImpl().propose(call);
  }
};

/// A fuselage along x at height 0.1 m, and two wings along ±y.
struct Plane {
  SceneBuilder s;
  int body, left, right;
  Plane(double left_span, double right_span) {
    body = s.stick({-0.2, 0, 0.1}, {0.2, 0, 0.1}, 0.04);
    left = s.plate({0, 0.02 + left_span / 2, 0.1}, Eigen::Vector3d::UnitY(), left_span,
                   Eigen::Vector3d::UnitX(), 0.08);
    right = s.plate({0, -0.02 - right_span / 2, 0.1}, Eigen::Vector3d::UnitY(), right_span,
                    Eigen::Vector3d::UnitX(), 0.08);
  }
  CueSet axis() const {
    CueSet cues;
    Cue c;
    c.id = cues::kAttachment;
    c.parts = {body};
    c.point = {0, 0, 0.1};
    c.direction = Eigen::Vector3d::UnitX();
    cues.add(c);
    return cues;
  }
};

}  // namespace

TEST_CASE("off_ground_support: two wings of the same size on both sides are accepted") {
  Fixture f;
  Plane p(0.25, 0.25);
  const std::vector<Hypothesis> hs = f.run(p.s.scan, p.axis());
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].accepted());
  CHECK(hs[0].primitives == std::vector<int>{p.left, p.right});
  CHECK(hs[0].measurements.at("size_ratio") == Approx(1.0));
  CHECK(hs[0].grade == Approx(1.0));
  REQUIRE(hs[0].cues_out.size() == 2);
  CHECK(hs[0].cues_out[0].id == cues::kWingNormal);
  CHECK(hs[0].cues_out[0].direction.z() == Approx(1.0));
}

TEST_CASE("off_ground_support: two wings of very different sizes are rejected") {
  Fixture f;
  Plane p(0.3, 0.1);
  const std::vector<Hypothesis> hs = f.run(p.s.scan, p.axis());
  REQUIRE(hs.size() == 1);
  CHECK_FALSE(hs[0].accepted());
  CHECK(hs[0].rejection == "wing areas differ by a factor 3 (at most max_size_ratio 1.6)");
}

TEST_CASE("off_ground_support: wings must share a normal and lie on opposite sides") {
  Fixture f;
  SceneBuilder s;
  const int body = s.stick({-0.2, 0, 0.1}, {0.2, 0, 0.1}, 0.04);
  s.plate({0, 0.145, 0.1}, Eigen::Vector3d::UnitY(), 0.25, Eigen::Vector3d::UnitX(), 0.08);
  s.plate({0, -0.02, 0.245}, Eigen::Vector3d::UnitZ(), 0.25, Eigen::Vector3d::UnitX(), 0.08);
  CueSet cues;
  Cue c;
  c.id = cues::kAttachment;
  c.parts = {body};
  c.point = {0, 0, 0.1};
  c.direction = Eigen::Vector3d::UnitX();
  cues.add(c);
  std::vector<Hypothesis> hs = f.run(s.scan, cues);
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].rejection == "wing normals 90.0 deg apart (at most 15.0 deg)");
  // two wings on the same side
  SceneBuilder t;
  const int b2 = t.stick({-0.2, 0, 0.1}, {0.2, 0, 0.1}, 0.04);
  t.plate({-0.1, 0.145, 0.1}, Eigen::Vector3d::UnitY(), 0.25, Eigen::Vector3d::UnitX(), 0.08);
  t.plate({0.1, 0.145, 0.1}, Eigen::Vector3d::UnitY(), 0.25, Eigen::Vector3d::UnitX(), 0.08);
  cues = CueSet{};
  c.parts = {b2};
  cues.add(c);
  hs = f.run(t.scan, cues);
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].rejection == "both wings lie on the same side of the attachment");
}

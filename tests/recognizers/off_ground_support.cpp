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

/// The attachment cue of an axis part along x through (0, 0, 0.1) m.
CueSet alongX(int part) {
  CueSet cues;
  Cue c;
  c.id = cues::kAttachment;
  c.parts = {part};
  c.point = {0, 0, 0.1};
  c.direction = Eigen::Vector3d::UnitX();
  cues.add(c);
  return cues;
}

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
  CueSet axis() const { return alongX(body); }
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
  // Each wing's reach from the axis: its span plus the 2 cm of the fuselage's half width.
  CHECK(hs[0].rejection ==
        "wing sizes differ by a factor 2.67 (reaches from the attachment's axis 0.320 m and "
        "0.120 m; at most max_size_ratio 1.6)");
  // Without the fuselage's axis, the spans' ratio and the areas' as a length.
  const std::vector<Hypothesis> free = f.run(p.s.scan, CueSet{});
  REQUIRE(free.size() == 1);
  CHECK(free[0].rejection ==
        "wing sizes differ by a factor 3 (spans 3, areas 3; at most max_size_ratio 1.6)");
}

TEST_CASE("off_ground_support: a wing cut at its root is compared by its tip's reach") {
  // The near wing whole, the far one's inner 10 cm given to the fuselage by the
  // segmentation: spans 0.25 and 0.15 m (1.67 apart), both tips 0.27 m out.
  Fixture f;
  SceneBuilder s;
  const int body = s.stick({-0.2, 0, 0.1}, {0.2, 0, 0.1}, 0.04);
  const int near =
      s.plate({0, 0.145, 0.1}, Eigen::Vector3d::UnitY(), 0.25, Eigen::Vector3d::UnitX(), 0.08);
  const int root =
      s.plate({0, -0.07, 0.1}, Eigen::Vector3d::UnitY(), 0.1, Eigen::Vector3d::UnitX(), 0.08);
  const int far =
      s.plate({0, -0.195, 0.1}, Eigen::Vector3d::UnitY(), 0.15, Eigen::Vector3d::UnitX(), 0.08);
  CueSet cues;
  Cue c = *alongX(body).find(cues::kAttachment);
  c.parts = {body, root};  // the fuselage with the far wing's root
  cues.add(c);
  const std::vector<Hypothesis> hs = f.run(s.scan, cues);
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].primitives == std::vector<int>{near, far});
  CHECK(hs[0].accepted());
  CHECK(hs[0].measurements.at("size_ratio") == Approx(1.0).margin(0.02));
  CHECK(hs[0].measurements.at("reach_2") == Approx(0.27).margin(0.005));
}

TEST_CASE("off_ground_support: fewer than two wing surfaces say what the other parts lack") {
  Fixture f;
  SceneBuilder s;
  const int body = s.stick({-0.2, 0, 0.1}, {0.2, 0, 0.1}, 0.04);
  const int wing =
      s.plate({0, 0.145, 0.1}, Eigen::Vector3d::UnitY(), 0.25, Eigen::Vector3d::UnitX(), 0.08);
  // a round rod beside the fuselage, and a plate 0.1 m off it in the air
  const int rod = s.stick({0, -0.05, 0.1}, {0, -0.3, 0.1}, 0.02);
  const int away =
      s.plate({0, -0.2, 0.3}, Eigen::Vector3d::UnitY(), 0.2, Eigen::Vector3d::UnitX(), 0.08);
  std::vector<Hypothesis> hs = f.run(s.scan, alongX(body));
  REQUIRE(hs.size() == 1);
  CHECK_FALSE(hs[0].accepted());
  CHECK(hs[0].primitives == std::vector<int>{wing});
  CHECK(hs[0].rejection == "1 wing surface (part " + std::to_string(wing) + "), two needed; part " +
                               std::to_string(rod) + ": not a plate or a flat strip; part " +
                               std::to_string(away) + ": not connected to the attachment [" +
                               std::to_string(body) +
                               "]: closest points 0.205 m apart (at most 0.030 m)");
  // Everything merged into the fuselage: nothing else to read.
  SceneBuilder t;
  const int all = t.stick({-0.2, 0, 0.1}, {0.2, 0, 0.1}, 0.04);
  hs = f.run(t.scan, alongX(all));
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].rejection == "0 wing surfaces, two needed; every other part is the attachment's [" +
                               std::to_string(all) + "]");
}

TEST_CASE("off_ground_support: one wing foreshortened by the view is compared by its span") {
  // The far wing's chord seen at 0.55 of the near one's (areas 1.8 apart: more than
  // max_size_ratio), its span whole: the same wing.
  Fixture f;
  SceneBuilder s;
  const int body = s.stick({-0.2, 0, 0.1}, {0.2, 0, 0.1}, 0.04);
  const int near =
      s.plate({0, 0.145, 0.1}, Eigen::Vector3d::UnitY(), 0.25, Eigen::Vector3d::UnitX(), 0.09);
  const int far =
      s.plate({0, -0.145, 0.1}, Eigen::Vector3d::UnitY(), 0.25, Eigen::Vector3d::UnitX(), 0.05);
  CueSet cues = alongX(body);
  const std::vector<Hypothesis> hs = f.run(s.scan, cues);
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].primitives == std::vector<int>{near, far});
  CHECK(hs[0].accepted());
  CHECK(hs[0].measurements.at("size_ratio") == Approx(1.0));
  // Without the fuselage's axis the spans decide, not the areas.
  const std::vector<Hypothesis> free = f.run(s.scan, CueSet{});
  REQUIRE(free.size() == 1);
  CHECK(free[0].accepted());
  CHECK(free[0].measurements.at("size_ratio") == Approx(std::sqrt(0.09 / 0.05)));
}

TEST_CASE("off_ground_support: flat strips are wings, strips lying along the axis are not") {
  Fixture f;
  Distribution tilt = Distribution::trapezoid(-1 * M_PI / 180, 0, 30 * M_PI / 180, 50 * M_PI / 180,
                                              Dimension::kAngle);
  tilt.unit = "deg";
  test::setDistribution(f.params, "wing_tilt", tilt);
  // Wings of 4 cm chord spanning 0.25 m each: the segmentation calls them sticks.
  SceneBuilder s;
  const int body = s.stick({-0.2, 0, 0.1}, {0.2, 0, 0.1}, 0.04);
  const int left =
      s.plate({0, 0.145, 0.1}, Eigen::Vector3d::UnitY(), 0.25, Eigen::Vector3d::UnitX(), 0.04);
  const int right =
      s.plate({0, -0.145, 0.1}, Eigen::Vector3d::UnitY(), 0.25, Eigen::Vector3d::UnitX(), 0.04);
  s.part(left).kind = s.part(right).kind = PartKind::kStick;
  s.part(left).direction = s.part(right).direction = Eigen::Vector3d::UnitY();
  CueSet cues = alongX(body);
  std::vector<Hypothesis> hs = f.run(s.scan, cues);
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].accepted());
  CHECK(hs[0].measurements.at("normal_angle") == Approx(0.0).margin(1e-6));
  CHECK(hs[0].measurements.at("wing_tilt") == Approx(0.0).margin(1e-6));
  CHECK(hs[0].measurements.at("reach") == Approx(0.27).margin(0.005));
  // The same strips lying along the axis beside it (the folded ribs of a closed
  // umbrella, two rails of a frame): they reach out only their width.
  SceneBuilder t;
  const int shaft = t.stick({-0.2, 0, 0.1}, {0.2, 0, 0.1}, 0.04);
  const int a =
      t.plate({0, 0.04, 0.1}, Eigen::Vector3d::UnitX(), 0.25, Eigen::Vector3d::UnitY(), 0.04);
  t.plate({0, -0.04, 0.1}, Eigen::Vector3d::UnitX(), 0.25, Eigen::Vector3d::UnitY(), 0.04);
  cues = alongX(shaft);
  hs = f.run(t.scan, cues);
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].rejection == "wing " + std::to_string(a) +
                               " reaches only 0.060 m out from the attachment's axis (at "
                               "least 0.5 of its length 0.250 m)");
  // Standing on edge, the wings' plane upright: no airplane lies on a wing's edge.
  SceneBuilder u;
  const int axis = u.stick({-0.2, 0, 0.1}, {0.2, 0, 0.1}, 0.04);
  u.plate({0, 0, 0.245}, Eigen::Vector3d::UnitZ(), 0.25, Eigen::Vector3d::UnitX(), 0.08);
  u.plate({0, 0, -0.045}, Eigen::Vector3d::UnitZ(), 0.25, Eigen::Vector3d::UnitX(), 0.08);
  cues = alongX(axis);
  hs = f.run(u.scan, cues);
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].rejection == "wing_tilt = 90.0 deg outside trapezoid[-1, 0, 30, 50] deg");
}

TEST_CASE("off_ground_support: wings must share a normal and lie on opposite sides") {
  Fixture f;
  SceneBuilder s;
  const int body = s.stick({-0.2, 0, 0.1}, {0.2, 0, 0.1}, 0.04);
  s.plate({0, 0.145, 0.1}, Eigen::Vector3d::UnitY(), 0.25, Eigen::Vector3d::UnitX(), 0.08);
  s.plate({0, -0.02, 0.245}, Eigen::Vector3d::UnitZ(), 0.25, Eigen::Vector3d::UnitX(), 0.08);
  CueSet cues = alongX(body);
  std::vector<Hypothesis> hs = f.run(s.scan, cues);
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].rejection == "wing normals 90.0 deg apart (at most 15.0 deg)");
  // two wings on the same side
  SceneBuilder t;
  const int b2 = t.stick({-0.2, 0, 0.1}, {0.2, 0, 0.1}, 0.04);
  t.plate({-0.1, 0.145, 0.1}, Eigen::Vector3d::UnitY(), 0.25, Eigen::Vector3d::UnitX(), 0.08);
  t.plate({0.1, 0.145, 0.1}, Eigen::Vector3d::UnitY(), 0.25, Eigen::Vector3d::UnitX(), 0.08);
  cues = alongX(b2);
  hs = f.run(t.scan, cues);
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].rejection == "both wings lie on the same side of the attachment");
}

// leg: single sticks reaching the ground, joined sticks, and the supported-surface cue.
#include "engine/recognizers/leg.h"

#include <algorithm>
#include <catch2/catch.hpp>

#include "engine/recognizers/cue_ids.h"
#include "tests/recognizers/scene_builder.h"

using Catch::Detail::Approx;
using namespace fclass;
using fclass::test::SceneBuilder;

TEST_CASE("leg: sticks standing on the ground, joined sticks, and the surface cue") {
  const ComponentSpec spec = legSpec();
  const ParamSet params = ParamSet::defaults(spec.params);
  const DesignPattern single = test::pattern("single_stick", "single_stick", 0.8, {});
  const DesignPattern joined = test::pattern("joined_sticks", "joined_sticks", 0.2,
                                             spec.realization("joined_sticks")->params);
  SceneBuilder s;
  const int seat =
      s.plate({0, 0, 0.45}, Eigen::Vector3d::UnitX(), 0.4, Eigen::Vector3d::UnitY(), 0.4);
  const int leg = s.stick({0.15, 0.15, 0}, {0.15, 0.15, 0.44}, 0.03);
  const int lower = s.stick({-0.15, 0.15, 0}, {-0.15, 0.15, 0.2}, 0.03);
  const int upper = s.stick({-0.15, 0.15, 0.21}, {-0.15, 0.15, 0.44}, 0.03);
  const int floating = s.stick({0.15, -0.15, 0.2}, {0.15, -0.15, 0.44}, 0.03);
  CueSet cues;
  Cue c;
  c.id = cues::kSupportedSurface;
  c.parts = {seat};
  c.value = 0.45;
  cues.add(c);
  RecognizerCall call{s.scan, params, {&single, &joined}, cues};
  const std::vector<Hypothesis> hs = legImpl().propose(call);
  std::vector<std::vector<int>> accepted;
  for (const Hypothesis& h : hs)
    if (h.accepted()) accepted.push_back(h.primitives);
  CHECK(accepted == std::vector<std::vector<int>>{{leg}, {lower, upper}});
  for (const Hypothesis& h : hs) {
    if (h.primitives == std::vector<int>{lower} && h.pattern == "single_stick")
      CHECK(h.rejection ==
            "the upper end is 0.250 m from the supported surface (at most max_top_gap 0.050 m)");
    if (h.primitives == std::vector<int>{floating})
      CHECK(h.rejection ==
            "the lower end is 0.200 m above the ground (at most ground_gap 0.030 m)");
  }
  REQUIRE(legShape(s.part(leg)).has_value());
  CHECK(legShape(s.part(leg))->thickness == Approx(0.03));
  CHECK(!legShape(s.part(seat)).has_value());
}

TEST_CASE("leg: ground_gap counts from the band removed with the support plane") {
  const ComponentSpec spec = legSpec();
  const ParamSet params = ParamSet::defaults(spec.params);  // ground_gap 3 cm
  const DesignPattern single = test::pattern("single_stick", "single_stick", 1.0, {});
  SceneBuilder s;
  // the lowest 5 cm were removed with the plane at this range: the leg is seen from 5 cm
  const int leg = s.stick({0, 0, 0.05}, {0, 0, 0.45}, 0.03);
  const CueSet cues;
  RecognizerCall call{s.scan, params, {&single}, cues};
  std::vector<Hypothesis> hs = legImpl().propose(call);
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].rejection ==
        "the lower end is 0.050 m above the ground (at most ground_gap 0.030 m)");
  // with the sensor 1 m from its foot, 0.006 m + 0.006 × 1² = 0.012 m went: still too high
  s.scan.sensor_origin = Eigen::Vector3d(0, -1, 0.05);
  s.scan.ground.removed_base = 0.006;
  s.scan.ground.removed_factor = 0.006;
  hs = legImpl().propose(call);
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].rejection ==
        "the lower end is 0.050 m above the ground (at most ground_gap 0.030 m + 0.012 m removed "
        "with the plane)");
  // at 2 m the band is 0.030 m: the leg stands on the ground
  s.scan.sensor_origin = Eigen::Vector3d(0, -2, 0.05);
  hs = legImpl().propose(call);
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].accepted());
  CHECK(hs[0].primitives == std::vector<int>{leg});
}

TEST_CASE("leg: a bent stick of two legs and a rail holds two legs, an L of leg and rail one") {
  SceneBuilder s;
  // Two legs 45 cm tall, 40 cm apart, joined at the top by a rail: one U-shaped part.
  const int u = s.polyline({{0, 0, 0}, {0, 0, 0.45}, {0.4, 0, 0.45}, {0.4, 0, 0}}, 0.03);
  const std::vector<LegShape> two = legShapes(s.scan, s.scan.parts[u]);
  REQUIRE(two.size() == 2);
  std::vector<double> xs = {two[0].bottom.x(), two[1].bottom.x()};
  std::sort(xs.begin(), xs.end());
  CHECK(xs[0] == Approx(0).margin(0.01));
  CHECK(xs[1] == Approx(0.4).margin(0.01));
  for (const LegShape& l : two) {
    CHECK(l.part == u);
    CHECK(l.bottom.z() == Approx(0).margin(0.02));
    CHECK(l.top.z() == Approx(0.45).margin(0.02));
    CHECK(l.top.head<2>() == l.bottom.head<2>());
    CHECK(l.thickness == Approx(0.03).margin(0.015));
  }
  // A leg and the rail it carries: the leg is the vertical run, not the chord to the
  // rail's far end.
  const int ell = s.polyline({{1, 0, 0}, {1, 0, 0.45}, {1.4, 0, 0.45}}, 0.03);
  const std::vector<LegShape> one = legShapes(s.scan, s.scan.parts[ell]);
  REQUIRE(one.size() == 1);
  CHECK(one[0].bottom.x() == Approx(1).margin(0.01));
  CHECK(one[0].top.x() == Approx(1).margin(0.01));
  CHECK(one[0].length == Approx(0.45).margin(0.02));
  // A straight stick is its own leg.
  const int rod = s.stick({2, 0, 0}, {2, 0, 0.45}, 0.03);
  const std::vector<LegShape> straight = legShapes(s.scan, s.scan.parts[rod]);
  REQUIRE(straight.size() == 1);
  CHECK(straight[0].length == Approx(s.scan.parts[rod].length));
}

TEST_CASE("leg: a straight leg flaring into the seat above it is as thick as its shaft") {
  fclass::test::SceneBuilder b;
  const int id = b.stick({0, 0, 0}, {0, 0, 0.4}, 0.03);
  // the flare: 3 cm of the leg's top widening to 12 cm where it meets the seat
  fclass::PrimitivePart& leg = b.part(id);
  for (double z = 0.37; z <= 0.4; z += 0.005)
    for (double x = -0.06; x <= 0.06; x += 0.005) {
      leg.point_indices.push_back(int(b.scan.points.size()));
      b.scan.points.push_back({x, 0, z});
      b.scan.point_part.push_back(id);
    }
  leg.thickness = 0.12;  // the overall width across, as the part's extents give it
  const std::vector<fclass::LegShape> legs = fclass::legShapes(b.scan, b.part(id));
  REQUIRE(legs.size() == 1);
  CHECK(legs[0].thickness == Approx(0.03).margin(0.004));
  CHECK(legs[0].length == Approx(0.4).margin(0.01));
}

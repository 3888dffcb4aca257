// leg: single sticks reaching the ground, joined sticks, and the supported-surface cue.
#include "engine/recognizers/leg.h"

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

// stabilizer: one fin (vertical), two similar fins (horizontal); the wings are excluded.
#include "engine/recognizers/stabilizer.h"

#include <catch2/catch.hpp>

#include "engine/recognizers/cue_ids.h"
#include "tests/recognizers/scene_builder.h"

using Catch::Detail::Approx;
using namespace fclass;
using fclass::test::SceneBuilder;

TEST_CASE("stabilizer: a fin, a fin pair, and the wings excluded by the wing_normal cue") {
  const ComponentSpec spec = stabilizerSpec();
  ParamSet params = ParamSet::defaults(spec.params);
  test::setDistribution(params, "area", Distribution::uniform(0.001, 0.02, Dimension::kArea));
  const DesignPattern fin = test::pattern("vertical_fin", "single_fin", 0.5, {});
  const DesignPattern pair =
      test::pattern("horizontal_pair", "fin_pair", 0.5, spec.realization("fin_pair")->params);
  SceneBuilder s;
  const int body = s.stick({-0.2, 0, 0.1}, {0.2, 0, 0.1}, 0.04);
  const int wing_l =
      s.plate({0, 0.145, 0.1}, Eigen::Vector3d::UnitY(), 0.25, Eigen::Vector3d::UnitX(), 0.08);
  const int wing_r =
      s.plate({0, -0.145, 0.1}, Eigen::Vector3d::UnitY(), 0.25, Eigen::Vector3d::UnitX(), 0.08);
  const int vfin =
      s.plate({-0.18, 0, 0.17}, Eigen::Vector3d::UnitX(), 0.08, Eigen::Vector3d::UnitZ(), 0.1);
  const int h1 =
      s.plate({-0.18, 0.06, 0.1}, Eigen::Vector3d::UnitY(), 0.08, Eigen::Vector3d::UnitX(), 0.05);
  const int h2 =
      s.plate({-0.18, -0.06, 0.1}, Eigen::Vector3d::UnitY(), 0.08, Eigen::Vector3d::UnitX(), 0.05);
  CueSet cues;
  Cue att;
  att.id = cues::kAttachment;
  att.parts = {body};
  cues.add(att);
  Cue wn;
  wn.id = cues::kWingNormal;
  wn.parts = {wing_l, wing_r};
  cues.add(wn);
  RecognizerCall single{s.scan, params, {&fin}, cues};
  std::vector<Hypothesis> hs = stabilizerImpl().propose(single);
  std::vector<std::vector<int>> accepted;
  for (const Hypothesis& h : hs)
    if (h.accepted()) accepted.push_back(h.primitives);
  // the wings are too large and excluded anyway; the three small plates are fins
  CHECK(accepted == std::vector<std::vector<int>>{{vfin}, {h1}, {h2}});
  for (const Hypothesis& h : hs) CHECK(h.primitives != std::vector<int>{wing_l});
  RecognizerCall two{s.scan, params, {&pair}, cues};
  hs = stabilizerImpl().propose(two);
  REQUIRE(!hs.empty());
  CHECK(hs[0].accepted());
  CHECK(hs[0].primitives == std::vector<int>{h1, h2});
  bool fin_pair_rejected = false;
  for (const Hypothesis& h : hs)
    if (h.primitives == std::vector<int>{vfin, h1})
      fin_pair_rejected = h.rejection == "areas differ by a factor 2";
  CHECK(fin_pair_rejected);
  CHECK(stabilizerImpl().estimateCount(single) == Approx(3));
  CHECK(stabilizerImpl().estimateCount(two) == Approx(3));
}

TEST_CASE("stabilizer: a small fin seen edge-on is a stick, a fin but never half a pair") {
  const ComponentSpec spec = stabilizerSpec();
  ParamSet params = ParamSet::defaults(spec.params);
  test::setDistribution(params, "area", Distribution::uniform(0.0001, 0.02, Dimension::kArea));
  const DesignPattern fin = test::pattern("vertical_fin", "single_fin", 0.5, {});
  const DesignPattern pair =
      test::pattern("horizontal_pair", "fin_pair", 0.5, spec.realization("fin_pair")->params);
  SceneBuilder s;
  const int body = s.stick({-0.2, 0, 0.1}, {0.2, 0, 0.1}, 0.04);
  // A fin 6 cm tall and 1 cm thick on the tail, seen from above: a stick, and another
  // stick of the same size beside it.
  const int edge_on = s.stick({-0.18, 0, 0.12}, {-0.18, 0, 0.18}, 0.01);
  s.stick({-0.18, 0.03, 0.12}, {-0.18, 0.03, 0.18}, 0.01);
  CueSet cues;
  Cue att;
  att.id = cues::kAttachment;
  att.parts = {body};
  cues.add(att);
  RecognizerCall single{s.scan, params, {&fin}, cues};
  std::vector<Hypothesis> hs = stabilizerImpl().propose(single);
  REQUIRE(!hs.empty());
  CHECK(hs[0].accepted());
  CHECK(hs[0].primitives == std::vector<int>{edge_on});
  CHECK(stabilizerImpl().estimateCount(single) == Approx(2));
  // Two sticks share no normal: no horizontal pair of them.
  RecognizerCall two{s.scan, params, {&pair}, cues};
  CHECK(stabilizerImpl().propose(two).empty());
  CHECK(stabilizerImpl().estimateCount(two) == Approx(0));
}

// wing: plates attached to the attachment cue's part.
#include "engine/recognizers/wing.h"

#include <catch2/catch.hpp>

#include "engine/recognizers/cue_ids.h"
#include "tests/recognizers/scene_builder.h"

using namespace fclass;
using fclass::test::SceneBuilder;

TEST_CASE("wing: plates touching the attachment are wings, others are not") {
  const ComponentSpec spec = wingSpec();
  const ParamSet params = ParamSet::defaults(spec.params);
  const DesignPattern plate = test::pattern("plate", "single_plate", 1.0, {});
  SceneBuilder s;
  const int body = s.stick({-0.2, 0, 0.1}, {0.2, 0, 0.1}, 0.04);
  const int on =
      s.plate({0, 0.145, 0.1}, Eigen::Vector3d::UnitY(), 0.25, Eigen::Vector3d::UnitX(), 0.08);
  const int off =
      s.plate({0, 0.6, 0.1}, Eigen::Vector3d::UnitY(), 0.25, Eigen::Vector3d::UnitX(), 0.08);
  CueSet cues;
  Cue c;
  c.id = cues::kAttachment;
  c.parts = {body};
  cues.add(c);
  RecognizerCall call{s.scan, params, {&plate}, cues};
  const std::vector<Hypothesis> hs = wingImpl().propose(call);
  REQUIRE(hs.size() == 2);
  CHECK(hs[0].primitives == std::vector<int>{on});
  CHECK(hs[0].accepted());
  CHECK(hs[0].measurements.at("span") == Catch::Detail::Approx(0.25));
  CHECK(hs[1].primitives == std::vector<int>{off});
  CHECK(hs[1].rejection.rfind("not connected to the attachment [0]: closest points", 0) == 0);
}

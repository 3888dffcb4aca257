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

TEST_CASE("wing: a bent strip flat across is a wing surface, a bent rod is not") {
  SceneBuilder s;
  const int strip =
      s.plate({0, 0.145, 0.1}, Eigen::Vector3d::UnitY(), 0.25, Eigen::Vector3d::UnitX(), 0.05);
  const int rod = s.stick({0, -0.05, 0.1}, {0, -0.3, 0.1}, 0.02);
  for (int id : {strip, rod}) {
    s.part(id).kind = PartKind::kStick;
    s.part(id).deformed = true;  // a nacelle under the wing, a dihedral
  }
  CHECK(isWingSurface(s.part(strip)));
  CHECK_FALSE(isWingSurface(s.part(rod)));
}

TEST_CASE("wing: a low wing piece joins its fuselage under the removed band") {
  // The support plane took everything up to 2 cm above the floor: a model's wing root
  // lying lower is not in the scan.
  const auto scene = [](double z, double gap) {
    SceneBuilder s;
    s.scan.ground.removed_base = 0.02;
    s.stick({-0.2, 0, 0.035}, {0.2, 0, 0.035}, 0.03);
    s.plate({0, 0.015 + gap + 0.06, z}, Eigen::Vector3d::UnitY(), 0.12, Eigen::Vector3d::UnitX(),
            0.06);
    return s;
  };
  SceneBuilder low = scene(0.025, 0.06);
  CHECK(joinedUnderBand(low.scan, low.part(1), {0}, 0.03));
  CHECK(wingObstacle(low.scan, low.part(1), {0}, 0.1, 0.03).empty());
  // The same gap in the air is seen: no join.
  SceneBuilder high = scene(0.2, 0.06);
  CHECK_FALSE(joinedUnderBand(high.scan, high.part(1), {0}, 0.03));
  CHECK(wingObstacle(high.scan, high.part(1), {0}, 0.1, 0.03)
            .rfind("not connected to the attachment [0]: closest points", 0) == 0);
  // Low but farther from the fuselage than the piece is long: another object.
  SceneBuilder far = scene(0.025, 0.2);
  CHECK_FALSE(joinedUnderBand(far.scan, far.part(1), {0}, 0.03));
}

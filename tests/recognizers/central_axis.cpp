// central_axis: proper and deformed sticks, a long cylindrical plate, and a shaft whose
// length the view cut short.
#include "engine/recognizers/central_axis.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "engine/parts/space_oracle.h"
#include "engine/recognizers/cue_ids.h"
#include "tests/recognizers/oracle_scene.h"
#include "tests/recognizers/scene_builder.h"

using Catch::Detail::Approx;
using namespace fclass;
using fclass::test::OracleScene;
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

namespace {

/// Straight sticks graded for a length of 0.6-2.4 m (0.4-3 m at all), in a scene seen
/// from where OracleScene's sensor is.
struct LongAxis {
  ComponentSpec spec = centralAxisSpec();
  ParamSet params = ParamSet::defaults(spec.params);
  DesignPattern straight = test::pattern("straight_stick", "straight_stick", 1.0, {});
  SceneBuilder s;
  LongAxis() {
    test::setDistribution(params, "length",
                          Distribution::trapezoid(0.4, 0.6, 2.4, 3.0, Dimension::kLength));
    s.scan.sensor_origin = Eigen::Vector3d(0, -1.5, 0.3);
  }
};

}  // namespace

TEST_CASE("central_axis: a shaft hidden under a canopy goes on up to it, seen short it does not") {
  LongAxis f;
  const ParamSet& params = f.params;
  const DesignPattern& straight = f.straight;
  SceneBuilder& s = f.s;
  // 0.2 m of a shaft seen below a canopy at 0.8 m
  const int shaft = s.stick({0, 0, 0.05}, {0, 0, 0.25}, 0.02);
  s.plate({0, 0, 0.8}, Eigen::Vector3d::UnitX(), 1.0, Eigen::Vector3d::UnitY(), 1.0);
  CueSet none;
  auto run = [&](const SpaceOracle* space) {
    RecognizerCall call{s.scan, params, {&straight}, none, space};
    const std::vector<Hypothesis> hs = centralAxisImpl().propose(call);
    REQUIRE(hs.size() == 1);
    CHECK(hs[0].primitives == std::vector<int>{shaft});
    return hs[0];
  };
  // without an oracle, or seen through to the wall: 0.2 m, too short
  Hypothesis h = run(nullptr);
  CHECK(h.rejection == "length = 0.200 m outside trapezoid[0.4, 0.6, 2.4, 3] m");
  const OracleScene wall(3.5);
  const SpaceOracle through(wall.scan, wall.sensor_to_object);
  h = run(&through);
  CHECK(h.measurements.at("length_unseen") == 0.0);
  CHECK(!h.accepted());
  // behind a board: up in 2 cm steps to the top of the object's bounds (the canopy's
  // height), not down: the object ends at the shaft's foot
  const OracleScene board(1.0);
  const SpaceOracle behind(board.scan, board.sensor_to_object);
  h = run(&behind);
  REQUIRE(h.accepted());
  CHECK(h.measurements.at("length_seen") == Approx(0.2));
  CHECK(h.measurements.at("length_unseen") == Approx(0.54));
  // the shortest length the distribution grades fully, of 32 steps through the interval
  const double length = h.measurements.at("length");
  CHECK(length == Approx(0.2 + 0.54 * 24 / 32));
  // length, thickness, tilt and the unseen share (half of it lost)
  CHECK(h.grade == Approx(std::pow(1 - 0.5 * (length - 0.2) / length, 0.25)));
  const Cue* top = nullptr;
  for (const Cue& c : h.cues_out)
    if (c.id == cues::kSupportTop) top = &c;
  REQUIRE(top);
  CHECK(top->point.z() == Approx(0.25 + 0.54));
}

TEST_CASE("central_axis: a level stick goes on beyond its ends, never back through itself") {
  LongAxis f;
  SceneBuilder& s = f.s;
  // 0.2 m of a level rod, and a plate whose ends bound the object 0.3 m beyond each end
  s.stick({-0.1, 0, 0.3}, {0.1, 0, 0.3}, 0.02);
  s.plate({0, 0.3, 0.3}, Eigen::Vector3d::UnitX(), 0.8, Eigen::Vector3d::UnitZ(), 0.2);
  const OracleScene board(1.0);
  const SpaceOracle behind(board.scan, board.sensor_to_object);
  CueSet none;
  RecognizerCall call{s.scan, f.params, {&f.straight}, none, &behind};
  const std::vector<Hypothesis> hs = centralAxisImpl().propose(call);
  REQUIRE(hs.size() == 1);
  // at most the 0.3 m the bounds leave on each side, in 2 cm steps
  CHECK(hs[0].measurements.at("length_unseen") <= 0.6 + 1e-9);
  CHECK(hs[0].measurements.at("length_unseen") >= 0.5);
}

TEST_CASE("central_axis: an axis cut into three pieces in a line is one collinear chain") {
  const ComponentSpec spec = centralAxisSpec();
  ParamSet params = ParamSet::defaults(spec.params);
  const DesignPattern chain = test::pattern("collinear_chain", "collinear_chain", 1.0, {});
  // A fuselage along x cut where two wings cross it: fore-body, hub, aft-body, and the
  // wings off the hub along y.
  SceneBuilder s;
  const int fore = s.stick({-0.16, 0, 0.05}, {-0.03, 0, 0.05}, 0.04);
  const int hub = s.stick({-0.03, 0, 0.05}, {0.03, 0, 0.05}, 0.04);
  const int aft = s.stick({0.03, 0, 0.05}, {0.16, 0, 0.05}, 0.04);
  const int left =
      s.plate({0, 0.11, 0.05}, Eigen::Vector3d::UnitY(), 0.18, Eigen::Vector3d::UnitX(), 0.06);
  const int right =
      s.plate({0, -0.11, 0.05}, Eigen::Vector3d::UnitY(), 0.18, Eigen::Vector3d::UnitX(), 0.06);
  for (int p : {fore, aft, left, right}) s.relate(hub, p, Connection::kConnected);
  CueSet none;
  RecognizerCall call{s.scan, params, {&chain}, none};
  const std::vector<Hypothesis> hs = centralAxisImpl().propose(call);
  // Fore-body, hub and aft-body; the wings and the hub make the other line. A wing and
  // a body half meet at a right angle: no chain.
  REQUIRE(hs.size() == 2);
  std::vector<std::vector<int>> found = {hs[0].primitives, hs[1].primitives};
  std::sort(found.begin(), found.end());
  CHECK(found[0] == std::vector<int>{fore, hub, aft});
  CHECK(found[1] == std::vector<int>{hub, left, right});
  for (const Hypothesis& h : hs) {
    CHECK(h.pattern == "collinear_chain");
    CHECK(h.accepted());
  }
  const Hypothesis& body = hs[0].primitives == found[0] ? hs[0] : hs[1];
  CHECK(body.measurements.at("length") == Approx(0.32).margin(0.01));
  // Of the hub's C(4, 2) connected pairs only the two lines are worth fitting: a body
  // half and a wing meet across the hub at 90 deg.
  CHECK(centralAxisImpl().estimateCount(call) == Approx(3 + 2));
}

TEST_CASE("central_axis: a wide surface between two sticks along it is no collinear chain") {
  const ComponentSpec spec = centralAxisSpec();
  ParamSet params = ParamSet::defaults(spec.params);
  const DesignPattern chain = test::pattern("collinear_chain", "collinear_chain", 1.0, {});
  // A 1.9 x 0.9 m surface between a rail at each end along its length: the three lie in
  // a line (a candidate), but their box is 2.5 x 0.9 m with 1.8 m2 of area: elongation
  // max(2.8, 3.4) below the stick's 4.
  SceneBuilder s;
  const int head = s.stick({-1.25, 0, 0.4}, {-0.95, 0, 0.4}, 0.05);
  const int top =
      s.plate({0, 0, 0.4}, Eigen::Vector3d::UnitZ(), 1.9, Eigen::Vector3d::UnitX(), 0.9);
  const int foot = s.stick({0.95, 0, 0.4}, {1.25, 0, 0.4}, 0.05);
  for (int p : {head, foot}) s.relate(top, p, Connection::kConnected);
  CueSet none;
  RecognizerCall call{s.scan, params, {&chain}, none};
  CHECK(centralAxisImpl().estimateCount(call) == Approx(2 + 1));
  CHECK(centralAxisImpl().propose(call).empty());
}

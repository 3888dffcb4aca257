// support_to_ground on constructed seats and legs: acceptance of four and three legs,
// rejection of unstable supports, pattern priority, cue restriction and n_h.
#include "engine/recognizers/support_to_ground.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "engine/recognizers/cue_ids.h"
#include "engine/recognizers/leg.h"
#include "tests/recognizers/oracle_scene.h"
#include "tests/recognizers/scene_builder.h"

using Catch::Detail::Approx;
using namespace fclass;
using fclass::test::OracleScene;
using fclass::test::SceneBuilder;

namespace {

struct Fixture {
  ComponentSpec spec = supportToGroundSpec();
  ParamSet params = ParamSet::defaults(spec.params);
  DesignPattern four, three, base, blob;
  std::vector<const DesignPattern*> patterns;
  Fixture() {
    test::setDistribution(params, "height",
                          Distribution::trapezoid(0.25, 0.35, 0.62, 0.85, Dimension::kLength));
    test::setDistribution(params, "leg_thickness",
                          Distribution::uniform(0.008, 0.12, Dimension::kLength));
    test::setNumber(params, "min_support_fraction", 0.4);
    four =
        test::pattern("four_legs", "legs", 0.45, spec.realization("legs")->params, {{"count", 4}});
    three =
        test::pattern("three_legs", "legs", 0.2, spec.realization("legs")->params, {{"count", 3}});
    base = test::pattern("one_leg_with_base", "leg_with_base", 0.15,
                         spec.realization("leg_with_base")->params);
    blob = test::pattern("blob", "blob", 0.2, spec.realization("blob")->params);
    patterns = {&four, &three, &base, &blob};
  }
  /// Only four legs, up to two of them hidden.
  void allowTwoHiddenOfFour() {
    four = test::pattern("four_legs", "legs", 0.45, spec.realization("legs")->params,
                         {{"count", 4}, {"max_hidden", 2}});
    patterns = {&four};
  }
  std::vector<Hypothesis> run(const SegmentedScan& scan, const CueSet& cues,
                              const SpaceOracle* space = nullptr) const {
    RecognizerCall call{scan, params, patterns, cues, space};
    return supportToGroundImpl().propose(call);
  }
  double count(const SegmentedScan& scan, const CueSet& cues) const {
    RecognizerCall call{scan, params, patterns, cues};
    return supportToGroundImpl().estimateCount(call);
  }
};

CueSet surfaceCue(int seat, double height) {
  CueSet cues;
  Cue c;
  c.id = cues::kSupportedSurface;
  c.parts = {seat};
  c.value = height;
  cues.add(c);
  return cues;
}

/// A level plate (a seat, a top) centred over the origin at `height` (m), `x` by `y` m.
int levelPlate(SceneBuilder& s, double height, double x, double y) {
  return s.plate({0, 0, height}, Eigen::Vector3d::UnitX(), x, Eigen::Vector3d::UnitY(), y);
}

/// Four 3 cm legs at (±0.17, ±0.17) m from the floor up to `top_z` (m), connected to part
/// `to`; their ids.
std::vector<int> fourLegsUnder(SceneBuilder& s, int to, double top_z) {
  std::vector<int> legs;
  for (double x : {-0.17, 0.17})
    for (double y : {-0.17, 0.17}) {
      legs.push_back(s.stick({x, y, 0.0}, {x, y, top_z}, 0.03));
      s.relate(to, legs.back(), Connection::kConnected);
    }
  return legs;
}

/// The front face of a 0.35 m box whose 0.4 m top (part `top`) is at 0.8 m: 0.4 m wide,
/// down to 0.45 m, connected to the top; its id.
int boxFrontFace(SceneBuilder& s, int top) {
  const int face =
      s.plate({0, -0.2, 0.625}, Eigen::Vector3d::UnitX(), 0.4, Eigen::Vector3d::UnitZ(), 0.35);
  s.relate(top, face, Connection::kConnected);
  return face;
}

/// A square seat of side `side` (m) at 0.45 m.
int seatPlate(SceneBuilder& s, double side = 0.4) { return levelPlate(s, 0.45, side, side); }

/// A scene with the 0.4 m seat at 0.45 m, seen from 1.5 m in front of it (-y) and 0.3 m up,
/// as the oracle scenes below see it; `*seat` is the seat's part id.
SceneBuilder seatSeenFromFront(int* seat) {
  SceneBuilder s;
  s.scan.sensor_origin = Eigen::Vector3d(0, -1.5, 0.3);
  *seat = seatPlate(s);
  return s;
}

const Hypothesis* best(const std::vector<Hypothesis>& hs, const std::string& pattern) {
  for (const Hypothesis& h : hs)
    if (h.pattern == pattern && h.accepted()) return &h;
  return nullptr;
}

}  // namespace

TEST_CASE("support_to_ground: four legs under a seat are a stable four-legged support") {
  Fixture f;
  SceneBuilder s;
  const int seat = seatPlate(s);
  for (double x : {-0.17, 0.17})
    for (double y : {-0.17, 0.17}) s.stick({x, y, 0}, {x, y, 0.44}, 0.03);
  const std::vector<Hypothesis> hs = f.run(s.scan, surfaceCue(seat, 0.45));
  REQUIRE(!hs.empty());
  const Hypothesis& h = hs.front();
  CHECK(h.accepted());
  CHECK(h.pattern == "four_legs");
  CHECK(h.primitives == std::vector<int>{1, 2, 3, 4});
  CHECK(h.grade == Approx(1.0));
  CHECK(h.measurements.at("height") == Approx(0.45));
  // 12 x 12 samples of the seat; the legs' square (0.34 m) holds 10 x 10 of them
  CHECK(h.measurements.at("support_fraction") == Approx(100.0 / 144));
  // the support_top cue: the four leg tops at 0.44 m
  REQUIRE(h.cues_out.size() == 1);
  CHECK(h.cues_out[0].id == cues::kSupportTop);
  CHECK(h.cues_out[0].points.size() == 4);
  CHECK(h.cues_out[0].value == Approx(0.44));
  CHECK(h.cues_out[0].parts == std::vector<int>{1, 2, 3, 4});
  // four legs before three: every accepted three-legged hypothesis grades lower
  for (const Hypothesis& other : hs)
    if (other.pattern == "three_legs" && other.accepted()) CHECK(other.grade < h.grade);
}

TEST_CASE("support_to_ground: three splayed legs are a stable three-legged support") {
  Fixture f;
  SceneBuilder s;
  const int seat = seatPlate(s, 0.36);
  for (int k = 0; k < 3; ++k) {
    const double a = 2 * M_PI * k / 3 + 0.3;
    s.stick({0.26 * std::cos(a), 0.26 * std::sin(a), 0},
            {0.14 * std::cos(a), 0.14 * std::sin(a), 0.44}, 0.03);
  }
  const std::vector<Hypothesis> hs = f.run(s.scan, surfaceCue(seat, 0.45));
  REQUIRE(!hs.empty());
  const Hypothesis& h = hs.front();
  CHECK(h.accepted());
  CHECK(h.pattern == "three_legs");
  CHECK(h.primitives == std::vector<int>{1, 2, 3});
  // relative prior 0.2 / 0.45, square-rooted, times full conformance
  CHECK(h.grade == Approx(std::sqrt(0.2 / 0.45)));
  CHECK(h.measurements.at("centre_margin") > 0.05);
  CHECK(h.measurements.at("support_fraction") >= 0.4);
  CHECK(best(hs, "four_legs") == nullptr);
}

TEST_CASE("support_to_ground: three legs in a line are unstable") {
  Fixture f;
  SceneBuilder s;
  const int seat = seatPlate(s);
  for (double x : {-0.15, 0.0, 0.15}) s.stick({x, 0, 0}, {x, 0, 0.44}, 0.03);
  const std::vector<Hypothesis> hs = f.run(s.scan, surfaceCue(seat, 0.45));
  REQUIRE(!hs.empty());
  for (const Hypothesis& h : hs) CHECK_FALSE(h.accepted());
  const Hypothesis* legs = nullptr;
  for (const Hypothesis& h : hs)
    if (h.pattern == "three_legs") legs = &h;
  REQUIRE(legs != nullptr);
  CHECK(legs->grade == 0.0);
  CHECK(legs->rejection ==
        "unstable: the connection points are collinear: their polygon has no area");
}

TEST_CASE("support_to_ground: the seat's centre outside the legs' polygon is unstable") {
  Fixture f;
  SceneBuilder s;
  const int seat = seatPlate(s);
  for (double x : {0.06, 0.18})
    for (double y : {-0.17, 0.17}) s.stick({x, y, 0}, {x, y, 0.44}, 0.03);
  const std::vector<Hypothesis> hs = f.run(s.scan, surfaceCue(seat, 0.45));
  const Hypothesis* h = nullptr;
  for (const Hypothesis& x : hs)
    if (x.pattern == "four_legs") h = &x;
  REQUIRE(h != nullptr);
  CHECK_FALSE(h->accepted());
  CHECK(h->rejection ==
        "unstable: the supported centre lies 0.060 m outside the polygon of the connection points");
}

TEST_CASE("support_to_ground: legs bunched under the centre support too little of the seat") {
  Fixture f;
  SceneBuilder s;
  const int seat = seatPlate(s);
  for (double x : {-0.05, 0.05})
    for (double y : {-0.05, 0.05}) s.stick({x, y, 0}, {x, y, 0.44}, 0.02);
  const std::vector<Hypothesis> hs = f.run(s.scan, surfaceCue(seat, 0.45));
  const Hypothesis* h = nullptr;
  for (const Hypothesis& x : hs)
    if (x.pattern == "four_legs") h = &x;
  REQUIRE(h != nullptr);
  CHECK_FALSE(h->accepted());
  CHECK(h->rejection.find("of the supported part's ground projection lies inside the support "
                          "polygon (at least 40%)") != std::string::npos);
  CHECK(h->measurements.at("support_fraction") == Approx(16.0 / 144));  // 4 x 4 of 12 x 12
}

TEST_CASE("support_to_ground: the supported surface cue restricts the legs and n_h") {
  Fixture f;
  SceneBuilder s;
  const int seat = seatPlate(s);
  for (double x : {-0.17, 0.17})
    for (double y : {-0.17, 0.17}) s.stick({x, y, 0}, {x, y, 0.44}, 0.03);
  const int far = s.stick({1.0, 1.0, 0}, {1.0, 1.0, 0.8}, 0.03);  // reaches nothing
  const CueSet cued = surfaceCue(seat, 0.45);
  for (const Hypothesis& h : f.run(s.scan, cued))
    CHECK(std::find(h.primitives.begin(), h.primitives.end(), far) == h.primitives.end());
  // n_h: 5 sticks on the ground without the cue: C(5,4) + C(5,3) + 5 (one leg) + 0 blobs;
  // with the cue only the 4 reaching the seat's height: C(4,4) + C(4,3) + 4.
  CHECK(f.count(s.scan, CueSet{}) == Approx(20));
  CHECK(f.count(s.scan, cued) == Approx(9));
  // W_r: the unknown supported surface doubles the work
  CHECK(expectedWork(f.spec, CueSet{}) == Approx(6.0));
  CHECK(expectedWork(f.spec, cued) == Approx(3.0));
}

TEST_CASE("support_to_ground: without a cue every plate the legs reach is tried") {
  Fixture f;
  SceneBuilder s;
  seatPlate(s);
  for (double x : {-0.17, 0.17})
    for (double y : {-0.17, 0.17}) s.stick({x, y, 0}, {x, y, 0.44}, 0.03);
  const std::vector<Hypothesis> hs = f.run(s.scan, CueSet{});
  REQUIRE(!hs.empty());
  CHECK(hs.front().pattern == "four_legs");
  CHECK(hs.front().measurements.at("supported_part") == 0);
}

TEST_CASE("support_to_ground: one leg with a base, and a leg without one") {
  Fixture f;
  SceneBuilder s;
  const int seat = seatPlate(s);
  s.stick({0.01, 0, 0.03}, {0.01, 0, 0.44}, 0.05);
  const int foot = levelPlate(s, 0.01, 0.45, 0.45);
  std::vector<Hypothesis> hs = f.run(s.scan, surfaceCue(seat, 0.45));
  const Hypothesis* h = best(hs, "one_leg_with_base");
  REQUIRE(h != nullptr);
  CHECK(h->primitives == std::vector<int>{1, foot});
  CHECK(h->grade == Approx(std::sqrt(0.15 / 0.45)));

  SceneBuilder bare;
  const int seat2 = seatPlate(bare);
  bare.stick({0.01, 0, 0.0}, {0.01, 0, 0.44}, 0.05);
  hs = f.run(bare.scan, surfaceCue(seat2, 0.45));
  REQUIRE(!hs.empty());
  CHECK(best(hs, "one_leg_with_base") == nullptr);
  CHECK(hs.front().rejection.find("unstable: only 0% of the supported part's ground projection") ==
        0);
}

TEST_CASE("support_to_ground: a column's base seen by one arm stands as the whole star") {
  Fixture f;
  SceneBuilder s;
  const int seat = seatPlate(s);
  const int column = s.stick({0.0, 0, 0.03}, {0.0, 0, 0.44}, 0.05);
  // one arm of a star base seen, 0.3 m long on the floor; the others hidden or lost
  const int arm = s.stick({0.02, 0, 0.015}, {0.3, 0, 0.015}, 0.03);
  std::vector<Hypothesis> hs = f.run(s.scan, surfaceCue(seat, 0.45));
  const Hypothesis* h = best(hs, "one_leg_with_base");
  REQUIRE(h != nullptr);
  CHECK(h->primitives == std::vector<int>{column, arm});
  // the farthest seen point of the base: the arm's tip and its half thickness
  CHECK(h->measurements.at("base_reach") == Approx(0.3).margin(0.002));
  const Cue* foot = nullptr;
  for (const Cue& c : h->cues_out)
    if (c.id == cues::kSupportFootprint) foot = &c;
  REQUIRE(foot != nullptr);
  REQUIRE(foot->points.size() == 12);
  // a disc of 0.7 of the reach round the column's foot
  CHECK(foot->points[0].head<2>().norm() ==
        Approx(0.7 * h->measurements.at("base_reach")).margin(0.005));
}

TEST_CASE("support_to_ground: a column whose base could lie in the band removed with the floor") {
  Fixture f;
  SceneBuilder s;
  const int seat = seatPlate(s);
  const int column = s.stick({0.01, 0, 0.05}, {0.01, 0, 0.44}, 0.05);
  s.scan.ground.removed_base = 0.04;  // a 4 cm band went with the plane: a star base's arms
  std::vector<Hypothesis> hs = f.run(s.scan, surfaceCue(seat, 0.45));
  const Hypothesis* h = best(hs, "one_leg_with_base");
  REQUIRE(h != nullptr);
  CHECK(h->primitives == std::vector<int>{column});
  CHECK(h->measurements.at("base_parts") == 0);
  // the base is unseen: its factor (one half) joins height and leg thickness (both 1)
  CHECK(h->conformance == Approx(std::cbrt(0.5)));
  CHECK(h->grade == Approx(std::sqrt(0.15 / 0.45) * std::cbrt(0.5)));
  const Cue* foot = nullptr;
  for (const Cue& c : h->cues_out)
    if (c.id == cues::kSupportFootprint) foot = &c;
  REQUIRE(foot != nullptr);
  REQUIRE(foot->points.size() == 12);
  CHECK((foot->points[0].head<2>() - Eigen::Vector2d(0.01 + 0.25, 0)).norm() < 1e-9);

  // where the band removed is thinner than the thinnest base (1 cm), a base would have
  // been seen: none is assumed
  s.scan.ground.removed_base = 0.005;
  hs = f.run(s.scan, surfaceCue(seat, 0.45));
  CHECK(best(hs, "one_leg_with_base") == nullptr);
}

TEST_CASE("support_to_ground: a seat outside the height range is rejected") {
  Fixture f;
  SceneBuilder s;
  const int seat = levelPlate(s, 0.95, 0.4, 0.4);
  for (double x : {-0.17, 0.17})
    for (double y : {-0.17, 0.17}) s.stick({x, y, 0}, {x, y, 0.94}, 0.03);
  const std::vector<Hypothesis> hs = f.run(s.scan, surfaceCue(seat, 0.95));
  REQUIRE(!hs.empty());
  CHECK_FALSE(hs.front().accepted());
  CHECK(hs.front().rejection == "height = 0.950 m outside trapezoid[0.25, 0.35, 0.62, 0.85] m");
}

TEST_CASE("support_to_ground: legs hidden behind the seat are extended when occluded") {
  Fixture f;
  SceneBuilder s;
  const int seat = seatPlate(s);
  std::vector<int> legs;
  for (double x : {-0.17, 0.17})
    for (double y : {-0.17, 0.17}) legs.push_back(s.stick({x, y, 0}, {x, y, 0.3}, 0.03));
  // without any relation the legs end 15 cm under the seat: nothing reaches it
  std::vector<Hypothesis> hs = f.run(s.scan, surfaceCue(seat, 0.45));
  CHECK(hs.empty());
  // an occluded adjacency is the hypothesis that they go on behind it, up to the seat
  for (int l : legs) s.relate(seat, l, Connection::kOccluded, 0.15);
  hs = f.run(s.scan, surfaceCue(seat, 0.45));
  REQUIRE(!hs.empty());
  CHECK(hs.front().accepted());
  CHECK(hs.front().pattern == "four_legs");
  CHECK(hs.front().primitives == legs);
  REQUIRE(hs.front().cues_out.size() == 1);
  CHECK(hs.front().cues_out[0].value == Approx(0.45));  // the extended tops
}

TEST_CASE("support_to_ground: a leg extended unseen ends on the seen surface above it") {
  Fixture f;
  SceneBuilder s;
  // a seat tilted 8 deg, rising toward +y: its plane is 2.4 cm higher over the rear legs
  // than at its centre, and its lowest point 2.8 cm lower
  const double slope = std::tan(8 * M_PI / 180);
  const int seat = s.plate({0, 0, 0.45}, Eigen::Vector3d::UnitX(), 0.4,
                           Eigen::Vector3d(0, 1, slope).normalized(), 0.4);
  std::vector<int> legs;
  for (double x : {-0.17, 0.17})
    for (double y : {-0.17, 0.17}) legs.push_back(s.stick({x, y, 0}, {x, y, 0.3}, 0.03));
  for (int l : legs) s.relate(seat, l, Connection::kOccluded, 0.15);
  const std::vector<Hypothesis> hs = f.run(s.scan, surfaceCue(seat, 0.45));
  REQUIRE(!hs.empty());
  REQUIRE(hs.front().accepted());
  REQUIRE(hs.front().cues_out.size() == 1);
  const std::vector<Eigen::Vector3d>& tops = hs.front().cues_out[0].points;
  REQUIRE(tops.size() == 4);
  for (const Eigen::Vector3d& t : tops) CHECK(t.z() == Approx(0.45 + t.y() * slope).margin(0.003));
}

TEST_CASE("support_to_ground: legs the sensor could not see, and a leg's place seen empty") {
  Fixture f;
  f.allowTwoHiddenOfFour();
  int seat = -1;
  SceneBuilder s = seatSeenFromFront(&seat);
  const int left = s.stick({-0.17, -0.17, 0}, {-0.17, -0.17, 0.44}, 0.03);
  const int right = s.stick({0.17, -0.17, 0}, {0.17, -0.17, 0.44}, 0.03);
  const CueSet cues = surfaceCue(seat, 0.45);
  auto run = [&](const SpaceOracle* space) { return f.run(s.scan, cues, space); };
  // two front legs alone stand in a line: without an oracle the rear ones cannot be
  // hypothesized
  std::vector<Hypothesis> hs = run(nullptr);
  REQUIRE(!hs.empty());
  CHECK(!hs.front().accepted());
  CHECK(hs.front().rejection ==
        "a hidden leg needs a space oracle to check that its place was not seen");
  // a board in front hides everything behind the front legs: the rear legs may be there
  const OracleScene hidden(1.0);
  const SpaceOracle behind(hidden.scan, hidden.sensor_to_object);
  hs = run(&behind);
  REQUIRE(!hs.empty());
  const Hypothesis& h = hs.front();
  CHECK(h.accepted());
  CHECK(h.primitives == std::vector<int>{left, right});
  CHECK(h.measurements.at("hidden_legs") == 2);
  CHECK(h.measurements.at("hidden_leg_seen_free_fraction") == 0.0);
  CHECK(h.grade < 1.0);
  REQUIRE(h.cues_out.size() == 1);
  CHECK(h.cues_out[0].points.size() == 4);  // the hidden legs' tops are contacts too
  CHECK(h.cues_out[0].points[2].head<2>().isApprox(Eigen::Vector2d(0.17, 0.17), 1e-9));
  CHECK(h.cues_out[0].points[3].head<2>().isApprox(Eigen::Vector2d(-0.17, 0.17), 1e-9));
  // the wall far behind: the sensor saw through the rear legs' places — no legs there
  const OracleScene open(3.5);
  const SpaceOracle through(open.scan, open.sensor_to_object);
  hs = run(&through);
  REQUIRE(!hs.empty());
  CHECK(!hs.front().accepted());
  CHECK(hs.front().rejection ==
        "the place of a hidden leg (0.17, 0.17) m was seen empty: 100% of its column is free "
        "space (at most 30%)");
}

TEST_CASE("support_to_ground: a hidden leg stands in for no seen one, faces of a leg are one") {
  Fixture f;
  f.allowTwoHiddenOfFour();
  const OracleScene hidden(1.0);  // everything behind a board: every place unseen
  const SpaceOracle behind(hidden.scan, hidden.sensor_to_object);
  int seat = -1;
  SceneBuilder s = seatSeenFromFront(&seat);
  const std::vector<int> legs = fourLegsUnder(s, seat, 0.44);
  // four legs seen on four spots: only the set of all four, no hidden leg beside some
  std::vector<Hypothesis> hs = f.run(s.scan, surfaceCue(seat, 0.45), &behind);
  REQUIRE(hs.size() == 1);
  CHECK(hs.front().accepted());
  CHECK(hs.front().primitives == legs);
  CHECK(hs.front().measurements.at("hidden_legs") == 0);
  CHECK(f.count(s.scan, surfaceCue(seat, 0.45)) == 1);
  // the two front legs, the left one seen as two faces 1.5 cm apart (one spot: closer
  // than twice its thickness): two spots, so the rear two may be hidden
  SceneBuilder t = seatSeenFromFront(&seat);
  const int face_a = t.stick({-0.18, -0.17, 0}, {-0.18, -0.17, 0.44}, 0.03);
  const int face_b = t.stick({-0.165, -0.17, 0}, {-0.165, -0.17, 0.44}, 0.03);
  const int right = t.stick({0.17, -0.17, 0}, {0.17, -0.17, 0.44}, 0.03);
  hs = f.run(t.scan, surfaceCue(seat, 0.45), &behind);
  const Hypothesis* two = best(hs, "four_legs");
  REQUIRE(two != nullptr);
  CHECK(two->measurements.at("hidden_legs") == 2);
  CHECK((two->primitives == std::vector<int>{face_a, right} ||
         two->primitives == std::vector<int>{face_b, right}));
}

TEST_CASE("support_to_ground: a hidden leg's place seen empty only at the floor has no leg") {
  Fixture f;
  f.allowTwoHiddenOfFour();
  int seat = -1;
  SceneBuilder s = seatSeenFromFront(&seat);
  s.stick({-0.17, -0.17, 0}, {-0.17, -0.17, 0.44}, 0.03);
  s.stick({0.17, -0.17, 0}, {0.17, -0.17, 0.44}, 0.03);
  // The rear legs' places (1.67 m from the sensor) are hidden above 6.6 cm by a board
  // 1 m away (image rows up to 30); below it the wall far behind is seen through (rows
  // 31 and down): the columns are mostly unseen, their feet seen empty.
  OracleScene view(3.5);
  for (int v = 0; v <= 30; ++v)
    for (int u = 0; u < view.scan.width; ++u) view.boardAt(u, v);
  const SpaceOracle space(view.scan, view.sensor_to_object);
  const std::vector<Hypothesis> hs = f.run(s.scan, surfaceCue(seat, 0.45), &space);
  REQUIRE(!hs.empty());
  const Hypothesis& h = hs.front();
  CHECK_FALSE(h.accepted());
  // the column as a whole is free for less than the bound: its foot decides
  CHECK(h.measurements.at("hidden_leg_seen_free_fraction") == Approx(0.13).margin(0.02));
  CHECK(h.rejection ==
        "the place of a hidden leg (0.17, 0.17) m was seen empty at the floor: 55% of the "
        "column's foot is free space (at most 50%)");
}

TEST_CASE("support_to_ground: a hidden splayed leg is looked for along its slant") {
  Fixture f;
  f.allowTwoHiddenOfFour();
  int seat = -1;
  SceneBuilder s = seatSeenFromFront(&seat);
  // front legs splayed 23 deg: their feet stand 13 cm further out than their tops
  s.stick({-0.30, -0.30, 0}, {-0.17, -0.17, 0.44}, 0.03);
  s.stick({0.30, -0.30, 0}, {0.17, -0.17, 0.44}, 0.03);
  // The wall behind is seen (3.5 m) only through a slit 11.6 px wide around the image's
  // centre column; elsewhere a board 1 m away hides everything. The rear legs' tops
  // (x = ±0.17 m, 1.67 m away: 5.1 px off centre) are in the slit, their splayed feet
  // (x = ±0.30 m, 1.8 m away: 8.3 px off) behind the board: a vertical column under
  // the top would be all seen free, the slanted leg's only near its top.
  OracleScene view(3.5);
  for (int v = 0; v < view.scan.height; ++v)
    for (int u = 0; u < view.scan.width; ++u)
      if (std::abs(u - 31.5) >= 5.8) view.boardAt(u, v);
  const SpaceOracle space(view.scan, view.sensor_to_object);
  const CueSet cues = surfaceCue(seat, 0.45);
  RecognizerCall call{s.scan, f.params, f.patterns, cues, &space};
  const std::vector<Hypothesis> hs = supportToGroundImpl().propose(call);
  REQUIRE(!hs.empty());
  const Hypothesis& h = hs.front();
  INFO(h.rejection);
  CHECK(h.accepted());
  CHECK(h.measurements.at("hidden_legs") == 2);
  // the slit's share of the slanted column (of a vertical one it would be all)
  CHECK(h.measurements.at("hidden_leg_seen_free_fraction") == Approx(0.234).margin(0.005));
}

TEST_CASE("support_to_ground: legs ending under the seat go on up to it where it was not seen") {
  Fixture f;
  int seat = -1;
  SceneBuilder s = seatSeenFromFront(&seat);
  std::vector<int> legs;
  for (double x : {-0.17, 0.17})
    for (double y : {-0.17, 0.17}) legs.push_back(s.stick({x, y, 0}, {x, y, 0.3}, 0.03));
  const CueSet cues = surfaceCue(seat, 0.45);
  auto run = [&](const SpaceOracle* space) { return f.run(s.scan, cues, space); };
  // the 15 cm between the legs' tops and the seat hidden behind a board: extended
  const OracleScene hidden(1.0);
  const SpaceOracle behind(hidden.scan, hidden.sensor_to_object);
  std::vector<Hypothesis> hs = run(&behind);
  REQUIRE(!hs.empty());
  CHECK(hs.front().accepted());
  CHECK(hs.front().pattern == "four_legs");
  CHECK(hs.front().primitives == legs);
  CHECK(hs.front().cues_out.at(0).value == Approx(0.45));
  // seen through: the legs stop short of the seat, nothing holds it
  const OracleScene open(3.5);
  const SpaceOracle through(open.scan, open.sensor_to_object);
  CHECK(run(&through).empty());
}

TEST_CASE(
    "support_to_ground: a gap under the seat within two sigma of depth noise is no evidence") {
  // Legs whose seen tops end 3 cm under the seat, beyond max_top_gap (set to 2 cm), and
  // a scan that sees through the gap. From 3.5 m a Kinect's two sigma is 3.7 cm: the
  // gap is not resolved and the legs go on up to the seat. Without range noise the gap
  // is seen free and nothing holds the seat.
  Fixture f;
  test::setNumber(f.params, "max_top_gap", 0.02);
  SceneBuilder s;
  s.scan.sensor_origin = Eigen::Vector3d(0, -3.5, 0.3);
  const int seat = seatPlate(s);
  std::vector<int> legs;
  for (double x : {-0.17, 0.17})
    for (double y : {-0.17, 0.17}) legs.push_back(s.stick({x, y, 0}, {x, y, 0.42}, 0.03));
  const CueSet cues = surfaceCue(seat, 0.45);
  const OracleScene open(3.5);
  const SpaceOracle through(open.scan, open.sensor_to_object);
  auto run = [&] {
    RecognizerCall call{s.scan, f.params, f.patterns, cues, &through};
    return supportToGroundImpl().propose(call);
  };
  const std::vector<Hypothesis> kinect = run();
  REQUIRE(!kinect.empty());
  CHECK(kinect.front().accepted());
  CHECK(kinect.front().pattern == "four_legs");
  CHECK(kinect.front().primitives == legs);
  s.scan.depth_noise.per_m2 = 0;
  CHECK(run().empty());
}

TEST_CASE("support_to_ground: a leg whose foot was hidden reaches the ground, one seen short not") {
  Fixture f;
  int seat = -1;
  SceneBuilder s = seatSeenFromFront(&seat);
  std::vector<int> legs;
  for (double x : {-0.17, 0.17})
    for (double y : {-0.17, 0.17}) {
      // the rear right leg is seen only from 0.2 m up: something in front hides its foot
      const double bottom = x > 0 && y > 0 ? 0.2 : 0.0;
      legs.push_back(s.stick({x, y, bottom}, {x, y, 0.44}, 0.03));
    }
  const CueSet cues = surfaceCue(seat, 0.45);
  auto run = [&](const SpaceOracle* space) { return f.run(s.scan, cues, space); };
  // hidden behind a board: the leg goes on down to the floor, four legs stand
  const OracleScene hidden(1.0);
  const SpaceOracle behind(hidden.scan, hidden.sensor_to_object);
  const std::vector<Hypothesis> seen_behind = run(&behind);
  const Hypothesis* four = best(seen_behind, "four_legs");
  REQUIRE(four);
  CHECK(four->primitives == legs);
  CHECK(four->grade == 1.0);
  // seen through to the wall: the leg was seen to stop 0.2 m above the floor
  const OracleScene open(3.5);
  const SpaceOracle through(open.scan, open.sensor_to_object);
  CHECK(best(run(&through), "four_legs") == nullptr);
  // without an oracle nothing tells whether the foot was hidden: not extended
  CHECK(best(run(nullptr), "four_legs") == nullptr);
}

namespace {

/// A 1.2 x 0.5 m seat at 0.45 m seen from the front, held by the body realization alone
/// (at its defaults); `body` runs it with no space oracle, behind a board that hides
/// everything under the seat, and with the wall far behind (everything seen through).
struct BodyScene {
  Fixture f;
  DesignPattern body;
  SceneBuilder s;
  int seat = -1;
  BodyScene() {
    body = test::pattern("body", "body", 1.0, f.spec.realization("body")->params);
    f.patterns = {&body};
    s.scan.sensor_origin = Eigen::Vector3d(0, -1.5, 0.3);
    seat = levelPlate(s, 0.45, 1.2, 0.5);
  }
  /// A sofa's front panel under the seat's front edge and the front 0.3 m of one arm down
  /// to the floor (the rest, the other arm and the back out of view); their ids.
  std::pair<int, int> frontAndArm() {
    const int front =
        s.plate({0, -0.25, 0.2}, Eigen::Vector3d::UnitX(), 1.2, Eigen::Vector3d::UnitZ(), 0.4);
    const int arm =
        s.plate({0.6, -0.1, 0.3}, Eigen::Vector3d::UnitY(), 0.3, Eigen::Vector3d::UnitZ(), 0.6);
    s.relate(seat, front, Connection::kConnected);
    s.relate(front, arm, Connection::kConnected);
    return {front, arm};
  }
  /// The single body hypothesis, without oracle (`view` 0), behind the board (1) or
  /// seen through (2).
  Hypothesis run(int view) const {
    const OracleScene board(1.0), wall(3.5);
    const SpaceOracle behind(board.scan, board.sensor_to_object);
    const SpaceOracle through(wall.scan, wall.sensor_to_object);
    const SpaceOracle* space = view == 0 ? nullptr : view == 1 ? &behind : &through;
    std::vector<Hypothesis> hs = f.run(s.scan, surfaceCue(seat, 0.45), space);
    REQUIRE(hs.size() == 1);
    return hs[0];
  }
};

}  // namespace

TEST_CASE("support_to_ground: a sofa's front and arm carry its seat, standing unseen behind") {
  BodyScene b;
  const auto [front, arm] = b.frontAndArm();
  // seen: the front's and the arm's lower edges, a triangle in front of the seat's centre
  Hypothesis h = b.run(0);
  CHECK(h.primitives == std::vector<int>{front, arm});
  CHECK(h.measurements.at("body_parts") == 2);
  CHECK(!h.accepted());
  CHECK(h.rejection ==
        "unstable: the supported centre lies 0.097 m outside the polygon of the connection "
        "points");
  // behind a board the sensor could not see under the seat: the unseen half mirrors the
  // seen one through the seat's centre (the back edge, the other arm)
  h = b.run(1);
  CHECK(h.accepted());
  CHECK(h.measurements.at("mirrored_contact_fraction") == 1.0);
  CHECK(h.measurements.count("unseen_footprint_fraction") == 0);
  // every corner mirrored: the factor 0.5, averaged with the height's full grade
  CHECK(h.grade == Approx(std::sqrt(0.5)));
  // the wall far behind: the floor was seen where the mirrored corners would stand
  h = b.run(2);
  CHECK(h.measurements.at("mirrored_contact_fraction") == 0.0);
  CHECK(h.measurements.at("open_column_fraction") == 1.0);
  CHECK(!h.accepted());
}

TEST_CASE(
    "support_to_ground: a body's mirrored half does not stand where its foot was seen empty") {
  BodyScene b;
  b.frontAndArm();
  // a board 1 m away hides the space behind the seat above about 9 cm; below it the floor
  // is seen through: the mirrored places' columns are mostly unseen, their feet free, as
  // where a panel or a leg stops short of the floor
  OracleScene view(3.5);
  for (int v = 0; v <= 29; ++v)
    for (int u = 0; u < view.scan.width; ++u) view.boardAt(u, v);
  const SpaceOracle space(view.scan, view.sensor_to_object);
  const std::vector<Hypothesis> hs = b.f.run(b.s.scan, surfaceCue(b.seat, 0.45), &space);
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].measurements.at("mirrored_contact_fraction") == 0.0);
  CHECK(hs[0].rejection ==
        "unstable: the supported centre lies 0.097 m outside the polygon of the connection "
        "points");
}

TEST_CASE("support_to_ground: a plinth closed underneath stands where the sensor could not see") {
  BodyScene b;
  // of the seat's plinth only 0.3 m of its front, at one end, is in view
  const int front =
      b.s.plate({0.45, -0.25, 0.2}, Eigen::Vector3d::UnitX(), 0.3, Eigen::Vector3d::UnitZ(), 0.4);
  b.s.relate(b.seat, front, Connection::kConnected);
  CHECK(!b.run(0).accepted());
  // behind a board: mirrored, the piece and its twin at the far end hold a quarter of the
  // seat; nothing under it was seen, so the plinth fills it
  Hypothesis h = b.run(1);
  CHECK(h.accepted());
  CHECK(h.measurements.at("mirrored_contact_fraction") == 1.0);
  CHECK(h.measurements.at("open_column_fraction") == 0.0);
  CHECK(h.measurements.at("unseen_footprint_fraction") == 1.0);
  // two factors of 0.5 (all mirrored, all unseen) and the height's 1
  CHECK(h.grade == Approx(std::cbrt(0.25)));
  // seen through to the wall: open underneath, it stands only on what was seen
  h = b.run(2);
  CHECK(!h.accepted());
  CHECK(h.measurements.at("open_column_fraction") == 1.0);
}

TEST_CASE("support_to_ground: a floating upholstered base stands on feet it hides") {
  BodyScene b;
  // the seat's upholstered front, from 0.12 m above the floor up to the seat: the feet
  // under it are not in the scan
  const int front =
      b.s.plate({0, -0.25, 0.28}, Eigen::Vector3d::UnitX(), 1.2, Eigen::Vector3d::UnitZ(), 0.32);
  b.s.relate(b.seat, front, Connection::kConnected);
  // the realization's default: a body stands only on what reaches the ground
  Hypothesis h = b.run(1);
  CHECK(h.rejection ==
        "the body's lowest point is 0.120 m above the ground (at most ground_gap 0.030 m)");
  // support_to_ground.yaml's 15 cm of hidden feet
  test::setNumber(b.body.params, "max_hidden_foot_height", 0.15);
  // behind a board nothing under the seat was seen: the feet may stand anywhere under it
  h = b.run(1);
  CHECK(h.accepted());
  CHECK(h.measurements.at("unseen_footprint_fraction") == 1.0);
  CHECK(h.grade == Approx(std::sqrt(0.5)));
  // seen through to the wall: the floor under the whole base was seen, no feet are there
  h = b.run(2);
  CHECK(!h.accepted());
  CHECK(h.rejection ==
        "the body's lowest point is 0.120 m above the ground and the floor was seen under all "
        "of it: no feet hide under it");
  // no oracle: nothing tells where the sensor could see
  CHECK(b.run(0).rejection ==
        "the body's lowest point is 0.120 m above the ground (at most ground_gap 0.030 m + "
        "max_hidden_foot_height 0.150 m)");
  // a base ending 0.25 m up floats higher than feet are tall
  b.s.scan.parts[front].min_z = 0.25;
  CHECK(b.run(1).rejection ==
        "the body's lowest point is 0.250 m above the ground (at most ground_gap 0.030 m + "
        "max_hidden_foot_height 0.150 m)");
}

/// The fixture with the body pattern alone.
struct BodyFixture : Fixture {
  DesignPattern body = test::pattern("body", "body", 1.0, spec.realization("body")->params);
  BodyFixture() { patterns = {&body}; }
};

TEST_CASE("support_to_ground: a body stands on what reaches the ground, not on a seat below") {
  BodyFixture f;
  SceneBuilder s;
  s.scan.sensor_origin = Eigen::Vector3d(0, -1.5, 0.3);
  const int seat = seatPlate(s);
  std::vector<int> legs;
  for (double x : {-0.17, 0.17})
    for (double y : {-0.17, 0.17}) {
      // the two front legs end 0.15 m above the floor
      legs.push_back(s.stick({x, y, y < 0 ? 0.15 : 0.0}, {x, y, 0.44}, 0.03));
      s.relate(seat, legs.back(), Connection::kConnected);
    }
  // a 0.2 m box on the seat: its top at 0.65 m, its front face down to the seat
  const int box_top = levelPlate(s, 0.65, 0.2, 0.2);
  const int box_front =
      s.plate({0, -0.1, 0.55}, Eigen::Vector3d::UnitX(), 0.2, Eigen::Vector3d::UnitZ(), 0.2);
  s.relate(box_top, box_front, Connection::kConnected);
  s.relate(box_front, seat, Connection::kConnected);
  // the seat: only the rear legs reach the ground, and they stand in a line
  std::vector<Hypothesis> hs = f.run(s.scan, surfaceCue(seat, 0.45));
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].primitives == legs);
  CHECK(!hs[0].accepted());
  CHECK(hs[0].rejection.rfind("unstable: ", 0) == 0);
  // a stick lying on the floor against a rear leg joins the body but carries nothing up:
  // its points along the floor are no footprint
  const int floor_stick = s.stick({0.17, 0.2, 0.01}, {0.17, -0.4, 0.01}, 0.02);
  s.relate(legs[1], floor_stick, Connection::kConnected);
  hs = f.run(s.scan, surfaceCue(seat, 0.45));
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].measurements.at("body_parts") == 5);
  CHECK(!hs[0].accepted());
  CHECK(hs[0].rejection.rfind("unstable: ", 0) == 0);
  // the box's top rests on the seat, which is no support of it
  hs = f.run(s.scan, surfaceCue(box_top, 0.65));
  REQUIRE(hs.size() == 1);
  CHECK(!hs[0].accepted());
  CHECK(hs[0].rejection ==
        "the surface rests on level part 0 (0.1600 m2, the surface 0.0400 m2): an object on a "
        "surface");
}

TEST_CASE("support_to_ground: a base's feet rising to their hub stand on the floor") {
  // A 0.6 m square top at 0.72 m on a column whose foot the top hides, its four feet
  // sloping from the hub at 0.13 m down to the floor 0.35 m out: they rise 11 cm, more
  // than twice their 4 cm width, though far less than a quarter of the top's height.
  BodyFixture f;
  SceneBuilder s;
  s.scan.sensor_origin = Eigen::Vector3d(0, -2.0, 1.2);
  const int top = levelPlate(s, 0.72, 0.6, 0.6);
  const int column = s.stick({0, 0, 0.15}, {0, 0, 0.71}, 0.06);
  s.relate(top, column, Connection::kConnected);
  std::vector<int> feet;
  for (const Eigen::Vector3d& out : {Eigen::Vector3d(0.35, 0, 0), Eigen::Vector3d(-0.35, 0, 0),
                                     Eigen::Vector3d(0, 0.35, 0), Eigen::Vector3d(0, -0.35, 0)}) {
    feet.push_back(s.stick({0, 0, 0.13}, out + Eigen::Vector3d(0, 0, 0.02), 0.04));
    s.relate(column, feet.back(), Connection::kConnected);
  }
  std::vector<Hypothesis> hs = f.run(s.scan, surfaceCue(top, 0.72));
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].accepted());
  // the same feet flat on the floor, 2 cm high, carry nothing up
  for (int id : feet) s.scan.parts[id].max_z = s.scan.parts[id].min_z + 0.02;
  hs = f.run(s.scan, surfaceCue(top, 0.72));
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].rejection ==
        "what of the body reaches the ground lies on it: no part there rises to a quarter of the "
        "surface's height, nor a stick twice its width");
}

TEST_CASE("support_to_ground: panel ends stand on their width, legs must spread wider") {
  // A 1.6 x 0.8 m top at 0.72 m on two panel ends 0.7 m apart, each 0.6 m deep: their
  // feet's hull (0.42 m2) holds 42 % of the samples of the top's projection.
  BodyFixture f;
  test::setNumber(f.params, "min_panel_footprint_fraction", 0.25);
  SceneBuilder s;
  s.scan.sensor_origin = Eigen::Vector3d(0, -2.0, 1.2);
  const int top = levelPlate(s, 0.72, 1.6, 0.8);
  std::vector<int> ends;
  for (double x : {-0.35, 0.35}) {
    ends.push_back(
        s.plate({x, 0, 0.35}, Eigen::Vector3d::UnitY(), 0.6, Eigen::Vector3d::UnitZ(), 0.7));
    s.relate(top, ends.back(), Connection::kConnected);
  }
  std::vector<Hypothesis> hs = f.run(s.scan, surfaceCue(top, 0.72));
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].primitives == ends);
  CHECK(hs[0].accepted());
  // without the panels' bound (the default) the body must hold half of the top
  test::setNumber(f.params, "min_panel_footprint_fraction", 1.0);
  hs = f.run(s.scan, surfaceCue(top, 0.72));
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].rejection ==
        "unstable: only 42% of the supported part's ground projection lies inside the support "
        "polygon (at least 50%)");
  // four legs at the panels' corners, seen as one body with a rail, are legs: half
  test::setNumber(f.params, "min_panel_footprint_fraction", 0.25);
  SceneBuilder legs;
  legs.scan.sensor_origin = s.scan.sensor_origin;
  const int top2 = levelPlate(legs, 0.72, 1.6, 0.8);
  const int rail = legs.stick({-0.35, -0.3, 0.6}, {0.35, -0.3, 0.6}, 0.03);
  legs.relate(top2, rail, Connection::kConnected);
  for (double x : {-0.35, 0.35})
    for (double y : {-0.3, 0.3}) {
      const int leg = legs.stick({x, y, 0.0}, {x, y, 0.71}, 0.04);
      legs.relate(top2, leg, Connection::kConnected);
    }
  hs = f.run(legs.scan, surfaceCue(top2, 0.72));
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].rejection.rfind("unstable: only ", 0) == 0);
}

TEST_CASE("support_to_ground: legs under a box's side hold no box's top") {
  // Four legs reaching up to a 0.4 m top at 0.8 m, and a face as wide hanging from its
  // front edge down to 0.45 m: a box on a chair whose legs were extended up behind it.
  Fixture f;
  f.patterns = {&f.four};
  test::setDistribution(f.params, "height",
                        Distribution::trapezoid(0.25, 0.35, 0.62, 0.95, Dimension::kLength));
  SceneBuilder s;
  s.scan.sensor_origin = Eigen::Vector3d(0, -1.5, 0.3);
  test::setNumber(f.params, "max_hanging_drop", 0.2);
  const int top = levelPlate(s, 0.8, 0.4, 0.4);
  fourLegsUnder(s, top, 0.79);
  // a stool's high seat on its legs
  CHECK(f.run(s.scan, surfaceCue(top, 0.8)).at(0).accepted());
  const int face = boxFrontFace(s, top);
  const std::vector<Hypothesis> hs = f.run(s.scan, surfaceCue(top, 0.8));
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].rejection ==
        "upright face " + std::to_string(face) +
            " hangs 0.350 m from the surface and ends 0.450 m above the ground (deeper than "
            "max_hanging_drop 0.200 m, higher than hanging_end_height 0.300 m): the surface is "
            "the top of a box standing on something");
}

TEST_CASE("support_to_ground: a box's side merged with the leg below it ends where it narrows") {
  BodyFixture f;
  test::setNumber(f.params, "max_hanging_drop", 0.2);
  test::setNumber(f.params, "hanging_end_height", 0.3);
  // The box of the test above, its front face joined by the segmentation to the chair's
  // front right leg under it: one upright part from the box's top down to the floor.
  SceneBuilder s;
  s.scan.sensor_origin = Eigen::Vector3d(0, -1.5, 0.3);
  const int top = levelPlate(s, 0.8, 0.4, 0.4);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i <= 40; ++i)
    for (int k = 0; k <= 35; ++k) pts.emplace_back(-0.2 + 0.01 * i, -0.2, 0.45 + 0.01 * k);
  for (int i = 0; i <= 3; ++i)
    for (int k = 0; k < 45; ++k) pts.emplace_back(0.17 + 0.01 * i, -0.2, 0.01 * k);
  const int face = s.cloud(pts, PartKind::kPlate, 0.4 * 0.35 + 0.03 * 0.45, false);
  s.relate(top, face, Connection::kConnected);
  for (double x : {-0.17, 0.17})
    for (double y : {-0.17, 0.17}) {
      if (x > 0 && y < 0) continue;  // the leg in the face
      const int leg = s.stick({x, y, 0.0}, {x, y, 0.44}, 0.03);
      s.relate(face, leg, Connection::kConnected);
    }
  std::vector<Hypothesis> hs = f.run(s.scan, surfaceCue(top, 0.8));
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].rejection ==
        "upright face 1 hangs 0.360 m from the surface and ends 0.440 m above the ground (deeper "
        "than max_hanging_drop 0.200 m, higher than hanging_end_height 0.300 m): the surface is "
        "the top of a box standing on something");
  // a front as wide as the seat down to the floor (an upholstered base's) is read whole:
  // with two rear legs it holds the surface
  SceneBuilder base;
  base.scan.sensor_origin = s.scan.sensor_origin;
  const int seat = levelPlate(base, 0.8, 0.4, 0.4);
  const int front =
      base.plate({0, -0.2, 0.4}, Eigen::Vector3d::UnitX(), 0.4, Eigen::Vector3d::UnitZ(), 0.8);
  base.relate(seat, front, Connection::kConnected);
  for (double x : {-0.17, 0.17}) {
    const int leg = base.stick({x, 0.17, 0.0}, {x, 0.17, 0.79}, 0.03);
    base.relate(seat, leg, Connection::kConnected);
  }
  hs = f.run(base.scan, surfaceCue(seat, 0.8));
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].accepted());
}

TEST_CASE("support_to_ground: aprons wrapping a corner are no level face the surface rests on") {
  BodyFixture f;
  SceneBuilder s;
  s.scan.sensor_origin = Eigen::Vector3d(0, -1.5, 0.3);
  const int seat = seatPlate(s);
  for (double x : {-0.17, 0.17})
    for (double y : {-0.17, 0.17}) {
      const int leg = s.stick({x, y, 0.0}, {x, y, 0.44}, 0.03);
      s.relate(seat, leg, Connection::kConnected);
    }
  // the front and right aprons, 8 cm deep under the seat's edges, in one deformed part:
  // in plan as wide as long (0.4 x 0.4 m), 8 cm high, 0.064 m2 of faces
  const int aprons = s.polyline({{-0.2, -0.2, 0.40}, {0.2, -0.2, 0.40}, {0.2, 0.2, 0.40}}, 0.08);
  s.relate(seat, aprons, Connection::kConnected);
  PrimitivePart& a = s.scan.parts[aprons];
  a.deformed = true;
  a.extents = Eigen::Vector3d(0.4, 0.4, 0.08);
  a.min_z = 0.36;
  a.max_z = 0.44;
  a.area = 0.1;  // more than half the seat's 0.16 m2
  std::vector<Hypothesis> hs = f.run(s.scan, surfaceCue(seat, 0.45));
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].accepted());
  // the same bounds as a plate are a level face under the seat: an object on a surface
  a.kind = PartKind::kPlate;
  a.direction = Eigen::Vector3d::UnitZ();
  hs = f.run(s.scan, surfaceCue(seat, 0.45));
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].rejection == "the surface rests on level part " + std::to_string(aprons) +
                               " (0.1000 m2, the surface 0.1600 m2): an object on a surface");
}

TEST_CASE("support_to_ground: a box's side hanging from the surface makes it a box's top") {
  BodyFixture f;
  // A chair whose seat a 0.35 m box hides: the box's top at 0.8 m, its front face down to
  // the hidden seat at 0.45 m, joined to the chair's four legs below it; seen from the
  // front as the other body scenes.
  SceneBuilder s;
  s.scan.sensor_origin = Eigen::Vector3d(0, -1.5, 0.3);
  const int top = levelPlate(s, 0.8, 0.4, 0.4);
  const int face = boxFrontFace(s, top);
  fourLegsUnder(s, face, 0.44);
  // without the bound the legs hold the box's top as they would a seat
  std::vector<Hypothesis> hs = f.run(s.scan, surfaceCue(top, 0.8));
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].accepted());
  // chair.yaml's bound: an apron hangs at most 0.2 m; this face 0.35 m, ending at 0.45 m
  test::setNumber(f.params, "max_hanging_drop", 0.2);
  hs = f.run(s.scan, surfaceCue(top, 0.8));
  REQUIRE(hs.size() == 1);
  CHECK(!hs[0].accepted());
  CHECK(hs[0].rejection ==
        "upright face 1 hangs 0.350 m from the surface and ends 0.450 m above the ground (deeper "
        "than max_hanging_drop 0.200 m, higher than hanging_end_height 0.300 m): the surface is "
        "the top of a box standing on something");
  // an upholstered front going down to short legs (its end below hanging_end_height) and
  // a narrow face (a leg's upper piece) are no box's sides
  test::setNumber(f.params, "hanging_end_height", 0.5);
  CHECK(f.run(s.scan, surfaceCue(top, 0.8))[0].accepted());
  test::setNumber(f.params, "hanging_end_height", 0.3);
  s.scan.parts[face].extents(0) = 0.15;
  CHECK(f.run(s.scan, surfaceCue(top, 0.8))[0].accepted());
}

TEST_CASE("support_to_ground: a pedestal whose top the seat's front edge hides is its body") {
  BodyFixture f;
  SceneBuilder s;
  s.scan.sensor_origin = Eigen::Vector3d(0, -1.5, 0.3);
  const int seat = seatPlate(s);
  // the seat's front rim, connected to it, and a pedestal under the seat's middle whose
  // top the rim hides: the segmentation relates the pedestal to the rim by occlusion only
  const int rim =
      s.plate({0, -0.2, 0.43}, Eigen::Vector3d::UnitX(), 0.4, Eigen::Vector3d::UnitZ(), 0.04);
  const int pedestal =
      s.plate({0, 0, 0.15}, Eigen::Vector3d::UnitX(), 0.35, Eigen::Vector3d::UnitZ(), 0.3);
  s.relate(seat, rim, Connection::kConnected);
  s.relate(rim, pedestal, Connection::kOccluded);
  std::vector<Hypothesis> hs = f.run(s.scan, surfaceCue(seat, 0.45));
  REQUIRE(hs.size() == 1);
  CHECK(hs[0].primitives == std::vector<int>{pedestal});
  // a part seen behind the rim but not under the seat is no part of its body
  s.part(pedestal).centroid.y() = 0.5;
  hs = f.run(s.scan, surfaceCue(seat, 0.45));
  CHECK(hs.empty());
}

TEST_CASE("support_to_ground: a frame's legs hold the seat through its rail, wider than the seat") {
  Fixture f;
  f.allowTwoHiddenOfFour();
  int seat = -1;
  SceneBuilder s = seatSeenFromFront(&seat);
  // An armchair's front frame in one bent part: two 3 cm legs 0.52 m apart, 10 cm in
  // front of the 0.4 m seat and 6 cm outside its sides, joined by a rail at 0.44 m that
  // meets the seat's front edge (the segmentation gave the rail that edge: they are
  // recorded as connected, their seen points 8.5 cm apart).
  const int frame = s.polyline(
      {{-0.26, -0.3, 0}, {-0.26, -0.3, 0.44}, {0.26, -0.3, 0.44}, {0.26, -0.3, 0}}, 0.03);
  s.relate(seat, frame, Connection::kConnected);
  const CueSet cues = surfaceCue(seat, 0.45);
  const OracleScene hidden(1.0);  // the rear legs' places hidden behind a board
  const SpaceOracle behind(hidden.scan, hidden.sensor_to_object);
  const std::vector<Hypothesis> hs = f.run(s.scan, cues, &behind);
  const Hypothesis* h = best(hs, "four_legs");
  REQUIRE(h != nullptr);
  CHECK(h->primitives == std::vector<int>{frame});
  CHECK(h->measurements.at("hidden_legs") == 2);
  // the hidden legs mirror the frame's, outside the seat's rear corners as far
  REQUIRE(h->cues_out.size() == 1);
  REQUIRE(h->cues_out[0].points.size() == 4);
  for (int k = 2; k < 4; ++k) {
    CHECK(std::abs(h->cues_out[0].points[k].x()) == Approx(0.26).margin(0.01));
    CHECK(h->cues_out[0].points[k].y() == Approx(0.3).margin(0.01));
  }
  // The same frame not joined to the seat holds nothing.
  SceneBuilder t = seatSeenFromFront(&seat);
  t.polyline({{-0.26, -0.3, 0}, {-0.26, -0.3, 0.44}, {0.26, -0.3, 0.44}, {0.26, -0.3, 0}}, 0.03);
  CHECK(best(f.run(t.scan, cues, &behind), "four_legs") == nullptr);
}

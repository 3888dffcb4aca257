// handle on a constructed upright body with a loop, a blocked loop, a narrow loop and a
// bar: sides, graspable dimensions and the free space for the fingers.
#include "engine/recognizers/handle.h"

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

namespace {

struct Fixture {
  ComponentSpec spec = handleSpec();
  ParamSet params = ParamSet::defaults(spec.params);
  DesignPattern two, one;
  std::vector<const DesignPattern*> patterns;
  Fixture() {
    test::setDistribution(params, "grasp_length",
                          Distribution::trapezoid(0.025, 0.04, 0.12, 0.15, Dimension::kLength));
    test::setDistribution(params, "grasp_thickness",
                          Distribution::trapezoid(0.003, 0.005, 0.025, 0.035, Dimension::kLength));
    test::setDistribution(params, "offset",
                          Distribution::trapezoid(0.01, 0.015, 0.05, 0.07, Dimension::kLength));
    test::setNumber(params, "finger_clearance", 0.012);
    two = test::pattern("two_sided", "two_sided", 0.7, {});
    one = test::pattern("one_sided", "one_sided", 0.3, {});
    patterns = {&two, &one};
  }
  std::vector<Hypothesis> run(const SegmentedScan& scan, const CueSet& cues = {},
                              const SpaceOracle* space = nullptr) const {
    RecognizerCall call{scan, params, patterns, cues, space};
    return handleImpl().propose(call);
  }
};

/// A C-shaped loop on the +x side of the body (radius 0.04 m): out by `reach` at
/// heights 0.025 and 0.075 m, thickness 8 mm.
int loop(SceneBuilder& s, double reach) {
  const double r = 0.04;
  return s.polyline({{r, 0, 0.075}, {r + reach, 0, 0.075}, {r + reach, 0, 0.025}, {r, 0, 0.025}},
                    0.008);
}

const Hypothesis* find(const std::vector<Hypothesis>& hs, int part, const std::string& pattern) {
  for (const Hypothesis& h : hs)
    if (h.primitives == std::vector<int>{part} && h.pattern == pattern) return &h;
  return nullptr;
}

}  // namespace

TEST_CASE("handle: a loop attached at both ends is a two-sided handle") {
  Fixture f;
  SceneBuilder s;
  const int body = s.cylinder({0, 0, 0}, 0.04, 0.1);
  const int h = loop(s, 0.03);
  const std::vector<Hypothesis> hs = f.run(s.scan);
  REQUIRE(!hs.empty());
  const Hypothesis& best = hs.front();
  CHECK(best.primitives == std::vector<int>{h});
  CHECK(best.pattern == "two_sided");
  CHECK(best.measurements.at("attachment_part") == body);
  CHECK(best.measurements.at("offset") == Approx(0.034).margin(0.001));
  CHECK(best.measurements.at("grasp_thickness") == Approx(0.008));
  CHECK(best.measurements.at("opening") == Approx(0.026).margin(0.001));
  CHECK(best.measurements.at("grasp_length") == Approx(0.05).margin(0.002));
  // no space oracle: the empty opening is unseen, not free — the grade is halved there
  CHECK(best.measurements.at("finger_space_blocked_fraction") == 0.0);
  CHECK(best.grades.at("finger_clearance") == Approx(0.5));
  CHECK(best.grade == Approx(std::pow(0.5, 0.25)));
  const Hypothesis* one = find(hs, h, "one_sided");
  REQUIRE(one != nullptr);
  CHECK(one->rejection == "attached at both ends");
}

TEST_CASE("handle: a loop the segmentation cut into three pieces is one handle") {
  Fixture f;
  SceneBuilder s;
  const int body = s.cylinder({0, 0, 0}, 0.04, 0.1);
  // the loop of the test above, cut at its two bends
  const double r = 0.04, reach = 0.03;
  const int top = s.stick({r, 0, 0.075}, {r + reach, 0, 0.075}, 0.008);
  const int grip = s.stick({r + reach, 0, 0.075}, {r + reach, 0, 0.025}, 0.008);
  const int bottom = s.stick({r + reach, 0, 0.025}, {r, 0, 0.025}, 0.008);
  s.relate(body, top, Connection::kConnected);
  s.relate(top, grip, Connection::kConnected);
  s.relate(grip, bottom, Connection::kConnected);
  s.relate(bottom, body, Connection::kConnected);
  const std::vector<Hypothesis> hs = f.run(s.scan);
  const Hypothesis* whole = nullptr;
  for (const Hypothesis& h : hs)
    if (h.primitives == std::vector<int>{top, grip, bottom} && h.pattern == "two_sided") whole = &h;
  REQUIRE(whole != nullptr);
  INFO(whole->rejection);
  CHECK(whole->accepted());
  CHECK(whole->measurements.at("attachment_part") == body);
  CHECK(whole->measurements.at("offset") == Approx(0.034).margin(0.002));
  CHECK(whole->measurements.at("grasp_length") == Approx(0.05).margin(0.003));
  // the grip alone touches no body: nothing to be a handle of; an arm alone is attached
  // at one end only
  CHECK(find(hs, grip, "two_sided") == nullptr);
  const Hypothesis* arm = find(hs, top, "two_sided");
  REQUIRE(arm != nullptr);
  CHECK(arm->rejection ==
        "attached at one end only: the other end's way to it runs along the handle's axis, "
        "through the handle");
  // a chain must run from the body back to it: the top arm and the grip do not
  for (const Hypothesis& h : hs) CHECK(h.primitives != std::vector<int>{top, grip});
}

TEST_CASE("handle: an end whose root the view hides is attached, seen apart it is not") {
  Fixture f;
  // the finger space of this scene is never seen free: only the roots are tested here
  test::setNumber(f.params, "min_free_fraction", 0.0);
  SceneBuilder s;
  s.cylinder({0, 0, 0}, 0.04, 0.1);
  // a grip in front of the body (toward the sensor, -y) on an arm at the top; its lower
  // end stands 2.1 cm off the surface (the 2 cm gap, plus up to the 8 mm thickness: a
  // root may run behind it), 2.5 cm along +y, across the grip
  const int h = s.polyline({{0, -0.04, 0.08}, {0, -0.065, 0.08}, {0, -0.065, 0.02}}, 0.008);
  // a board in front of everything: the space between the end and the body is unseen
  const OracleScene board(1.0);
  const SpaceOracle behind(board.scan, board.sensor_to_object);
  std::vector<Hypothesis> hs = f.run(s.scan, {}, &behind);
  const Hypothesis* two = find(hs, h, "two_sided");
  REQUIRE(two != nullptr);
  INFO(two->rejection);
  CHECK(two->accepted());
  CHECK(two->measurements.at("hidden_root") == 1.0);
  CHECK(two->grades.at("hidden_root") == Approx(0.5));
  // seen through to a wall far behind: free space between the end and the body
  const OracleScene wall(3.5);
  const SpaceOracle through(wall.scan, wall.sensor_to_object);
  hs = f.run(s.scan, {}, &through);
  two = find(hs, h, "two_sided");
  REQUIRE(two != nullptr);
  CHECK(two->rejection ==
        "attached at one end only: free space is seen between the other end and it");
  CHECK(two->measurements.at("hidden_root") == 0.0);
}

TEST_CASE("handle: a strap's ends on small feet of a large body are attached") {
  Fixture f;
  test::setDistribution(f.params, "offset",
                        Distribution::trapezoid(0.03, 0.05, 0.4, 0.6, Dimension::kLength));
  test::setDistribution(f.params, "grasp_length",
                        Distribution::trapezoid(0.08, 0.12, 0.5, 0.7, Dimension::kLength));
  SceneBuilder s;
  // a bag's top, 0.3 m square, with the strap's two feet rising 3.5 cm from it: the
  // feet are 18 of the body's 7414 points, listed after the top's (a strided sample of
  // the body misses them)
  std::vector<Eigen::Vector3d> body;
  for (double x = -0.15; x <= 0.15 + 1e-9; x += 0.0035)
    for (double y = -0.15; y <= 0.15 + 1e-9; y += 0.0035) body.push_back({x, y, 0.3});
  for (double foot : {-0.08, 0.08})
    for (double z = 0.303; z <= 0.335 + 1e-9; z += 0.004) body.push_back({foot, -0.006, z});
  REQUIRE(body.size() == 7414);
  const int top = s.cloud(body, PartKind::kPlate, 0.09, true);
  // the strap: an arch from one foot's top to the other's, 9 cm high
  std::vector<Eigen::Vector3d> arch;
  for (int k = 0; k <= 12; ++k) {
    const double a = M_PI * k / 12;
    arch.push_back({-0.08 * std::cos(a), 0, 0.338 + 0.09 * std::sin(a)});
  }
  const int strap = s.polyline(arch, 0.012);
  s.relate(top, strap, Connection::kConnected);
  const std::vector<Hypothesis> hs = f.run(s.scan);
  const Hypothesis* two = find(hs, strap, "two_sided");
  REQUIRE(two != nullptr);
  INFO(two->rejection);
  CHECK(two->accepted());
  CHECK(two->measurements.at("end_contacts") == 2);
  CHECK(two->measurements.at("grasp_length") == Approx(0.16).margin(0.01));
}

TEST_CASE("handle: a loop whose opening is filled is rejected") {
  Fixture f;
  SceneBuilder s;
  s.cylinder({0, 0, 0}, 0.04, 0.1);
  const int h = loop(s, 0.03);
  s.plate({0.055, 0, 0.05}, Eigen::Vector3d::UnitZ(), 0.04, Eigen::Vector3d::UnitX(), 0.018, 0.002);
  const std::vector<Hypothesis> hs = f.run(s.scan);
  const Hypothesis* two = find(hs, h, "two_sided");
  REQUIRE(two != nullptr);
  CHECK_FALSE(two->accepted());
  CHECK(two->rejection.rfind("no room for fingers: ", 0) == 0);
  for (const Hypothesis& x : hs) CHECK_FALSE(x.grade >= 0.5);
}

TEST_CASE("handle: stray points in the opening also block it, a few do not") {
  Fixture f;
  for (int n : {2, 60}) {
    SceneBuilder s;
    s.cylinder({0, 0, 0}, 0.04, 0.1);
    const int h = loop(s, 0.03);
    std::vector<Eigen::Vector3d> stray;
    for (int i = 0; i < n; ++i)
      stray.emplace_back(0.045 + 0.015 * (i % 10) / 10.0, 0.0, 0.04 + 0.02 * ((i / 10) % 6) / 6.0);
    s.loosePoints(stray);
    const std::vector<Hypothesis> hs = f.run(s.scan);
    const Hypothesis* two = find(hs, h, "two_sided");
    REQUIRE(two != nullptr);
    CHECK(two->accepted() == (n == 2));
  }
}

TEST_CASE("handle: a loop too close to the body leaves no room for fingers") {
  Fixture f;
  SceneBuilder s;
  s.cylinder({0, 0, 0}, 0.04, 0.1);
  const int h = loop(s, 0.015);
  const std::vector<Hypothesis> hs = f.run(s.scan);
  const Hypothesis* two = find(hs, h, "two_sided");
  REQUIRE(two != nullptr);
  CHECK(two->rejection ==
        "the opening between the handle and the part is 0.011 m (fingers need finger_clearance "
        "0.012 m)");
}

TEST_CASE("handle: a bar attached at one end is a one-sided handle") {
  Fixture f;
  test::setDistribution(f.params, "offset", Distribution::uniform(0.0, 0.2, Dimension::kLength));
  SceneBuilder s;
  s.cylinder({0, 0, 0}, 0.04, 0.1);
  const int bar = s.stick({0.04, 0, 0.05}, {0.14, 0, 0.05}, 0.02);
  const std::vector<Hypothesis> hs = f.run(s.scan);
  const Hypothesis* one = find(hs, bar, "one_sided");
  REQUIRE(one != nullptr);
  CHECK(one->accepted());
  CHECK(one->measurements.at("grasp_length") == Approx(0.1));
  CHECK(one->grade == Approx(std::sqrt(0.3 / 0.7) * std::pow(0.5, 0.25)));
  const Hypothesis* two = find(hs, bar, "two_sided");
  REQUIRE(two != nullptr);
  CHECK(two->rejection ==
        "attached at one end only: the other end stands 0.076 m off it (a hidden root reaches "
        "0.040 m)");
}

TEST_CASE("handle: a grip seen from one side keeps its own points out of the finger space") {
  Fixture f;
  test::setDistribution(f.params, "offset", Distribution::uniform(0.0, 0.2, Dimension::kLength));
  SceneBuilder s;
  s.cylinder({0, 0, 0}, 0.04, 0.1);
  // the sensor sees the bar's near half: its points' centroid lies in front of its axis
  const int bar = s.polyline({{0.04, 0, 0.05}, {0.14, 0, 0.05}}, 0.03, true);
  const std::vector<Hypothesis> hs = f.run(s.scan);
  const Hypothesis* one = find(hs, bar, "one_sided");
  REQUIRE(one != nullptr);
  INFO(one->rejection);
  CHECK(one->accepted());
  CHECK(one->measurements.at("finger_space_blocked_fraction") == 0.0);
}

TEST_CASE("handle: the attachment cue restricts the handle to parts on that attachment") {
  Fixture f;
  SceneBuilder s;
  const int body = s.cylinder({0, 0, 0}, 0.04, 0.1);
  const int h = loop(s, 0.03);
  const int other = s.cylinder({0.5, 0, 0}, 0.05, 0.12);
  const int far_loop =
      s.polyline({{0.55, 0, 0.09}, {0.59, 0, 0.09}, {0.59, 0, 0.03}, {0.55, 0, 0.03}}, 0.008);
  CueSet cues;
  Cue c;
  c.id = cues::kAttachment;
  c.parts = {body};
  cues.add(c);
  const std::vector<Hypothesis> cued = f.run(s.scan, cues);
  REQUIRE(!cued.empty());
  CHECK(cued.front().primitives == std::vector<int>{h});
  const Hypothesis* far = find(cued, far_loop, "two_sided");
  REQUIRE(far != nullptr);
  CHECK(far->rejection == "no end within max_attachment_gap of the attachment");
  for (const Hypothesis& x : cued)
    if (x.primitives == std::vector<int>{other})
      CHECK(x.rejection == "not smaller than the part it is attached to");
  // without the cue both loops are handles (each of its own body)
  int accepted = 0;
  for (const Hypothesis& x : f.run(s.scan)) accepted += x.accepted() ? 1 : 0;
  CHECK(accepted == 2);
  // n_h: with the cue, parts recorded as adjacent to the body, times two patterns
  s.relate(body, h, Connection::kConnected);
  s.relate(other, far_loop, Connection::kConnected);
  RecognizerCall call{s.scan, f.params, f.patterns, cues};
  CHECK(handleImpl().estimateCount(call) == Approx(2));
  CueSet none;
  RecognizerCall uncued{s.scan, f.params, f.patterns, none};
  CHECK(handleImpl().estimateCount(uncued) == Approx(4));
}

TEST_CASE("handle: a bar continuing the body's axis past its end needs attach_at_ends") {
  Fixture f;
  test::setDistribution(f.params, "offset", Distribution::uniform(0.0, 0.2, Dimension::kLength));
  SceneBuilder s;
  s.cylinder({0, 0, 0}, 0.04, 0.1);
  test::setDistribution(f.params, "grasp_thickness",
                        Distribution::uniform(0.0, 0.1, Dimension::kLength));
  // a bar standing on the open body's rim, on its axis (a roller's handle; a stem)
  const int bar = s.stick({0, 0, 0.105}, {0, 0, 0.17}, 0.05);
  std::vector<Hypothesis> hs = f.run(s.scan);
  const Hypothesis* one = find(hs, bar, "one_sided");
  REQUIRE(one != nullptr);
  CHECK(one->rejection ==
        "attached to the end of the part, along its axis (attach_at_ends is off)");
  test::setNumber(f.params, "attach_at_ends", 1);
  hs = f.run(s.scan);
  one = find(hs, bar, "one_sided");
  REQUIRE(one != nullptr);
  CHECK(one->accepted());
  // past the end the distance is to the end disc: the bar's far end is 0.07 m off
  CHECK(one->measurements.at("offset") == Approx(0.07).margin(0.003));
}

TEST_CASE("handle: a bar whose root behind the part's end is unseen is attached, seen apart not") {
  Fixture f;
  test::setDistribution(f.params, "offset", Distribution::uniform(0.0, 0.2, Dimension::kLength));
  test::setDistribution(f.params, "grasp_thickness",
                        Distribution::uniform(0.0, 0.1, Dimension::kLength));
  test::setNumber(f.params, "attach_at_ends", 1);
  test::setNumber(f.params, "min_free_fraction", 0.0);
  SceneBuilder s;
  const int body = s.cylinder({0, 0, 0}, 0.04, 0.1);
  // a roller's far handle on its axis, its seen end 2.3 cm past the end disc: the 2 cm
  // gap plus up to the bar's 2.5 cm thickness, the joint hidden behind the roller's rim
  // (the segmentation records the depth jump between them)
  const int bar = s.stick({0, 0, 0.123}, {0, 0, 0.19}, 0.025);
  s.relate(body, bar, Connection::kOccluded, 0.023);
  const OracleScene board(1.0);
  const SpaceOracle behind(board.scan, board.sensor_to_object);
  std::vector<Hypothesis> hs = f.run(s.scan, {}, &behind);
  const Hypothesis* one = find(hs, bar, "one_sided");
  REQUIRE(one != nullptr);
  INFO(one->rejection);
  CHECK(one->accepted());
  CHECK(one->measurements.at("hidden_root") == 1.0);
  CHECK(one->grades.at("hidden_root") == Approx(0.5));
  // seen through to a wall far behind: free space between the bar's end and the disc
  const OracleScene wall(3.5);
  const SpaceOracle through(wall.scan, wall.sensor_to_object);
  hs = f.run(s.scan, {}, &through);
  one = find(hs, bar, "one_sided");
  REQUIRE(one != nullptr);
  CHECK(one->rejection ==
        "no end within max_attachment_gap of the attachment: free space is seen between its "
        "nearer end and it");
  // beyond the thickness a hidden root does not reach
  SceneBuilder far;
  const int far_body = far.cylinder({0, 0, 0}, 0.04, 0.1);
  const int lifted = far.stick({0, 0, 0.15}, {0, 0, 0.21}, 0.025);
  far.relate(far_body, lifted, Connection::kOccluded, 0.05);
  hs = f.run(far.scan, {}, &behind);
  one = find(hs, lifted, "one_sided");
  REQUIRE(one != nullptr);
  CHECK(one->rejection ==
        "no end within max_attachment_gap of the attachment: its nearer end stands 0.050 m off "
        "it (a hidden root reaches 0.045 m)");
}

TEST_CASE("handle: a grip split along its length, a cm off the body's end, is one handle") {
  Fixture f;
  test::setDistribution(f.params, "offset", Distribution::uniform(0.0, 0.2, Dimension::kLength));
  test::setDistribution(f.params, "grasp_thickness",
                        Distribution::uniform(0.0, 0.1, Dimension::kLength));
  test::setNumber(f.params, "attach_at_ends", 1);
  SceneBuilder s;
  const int body = s.cylinder({0, 0, 0}, 0.04, 0.1);
  // a roller's grip on its axis, 1 cm past its end (the joint not seen), that the
  // segmentation cut into two halves side by side: no relation reads them as touching it
  const int left = s.stick({-0.006, 0, 0.11}, {-0.006, 0, 0.17}, 0.012);
  const int right = s.stick({0.006, 0, 0.11}, {0.006, 0, 0.17}, 0.012);
  s.relate(left, right, Connection::kConnected);
  s.relate(body, left, Connection::kDisconnected, 0.01);
  s.relate(body, right, Connection::kDisconnected, 0.01);
  const std::vector<Hypothesis> hs = f.run(s.scan);
  const Hypothesis* whole = nullptr;
  for (const Hypothesis& h : hs)
    if (h.primitives == std::vector<int>{left, right} && h.pattern == "one_sided") whole = &h;
  REQUIRE(whole != nullptr);
  INFO(whole->rejection);
  CHECK(whole->accepted());
  // one-sided: the grip's length is the joined part's
  CHECK(whole->measurements.at("grasp_length") == Approx(0.06).margin(0.004));
  // farther off than max_attachment_gap the halves touch nothing: no chain of them
  SceneBuilder far;
  far.cylinder({0, 0, 0}, 0.04, 0.1);
  const int l2 = far.stick({-0.006, 0, 0.15}, {-0.006, 0, 0.21}, 0.012);
  const int r2 = far.stick({0.006, 0, 0.15}, {0.006, 0, 0.21}, 0.012);
  far.relate(l2, r2, Connection::kConnected);
  far.relate(0, l2, Connection::kDisconnected, 0.05);
  far.relate(0, r2, Connection::kDisconnected, 0.05);
  for (const Hypothesis& h : f.run(far.scan)) CHECK(h.primitives != std::vector<int>{l2, r2});
}

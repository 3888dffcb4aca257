#include "engine/search/class_verifier.h"

#include <catch2/catch.hpp>
#include <random>

#include "engine/recognizers/builtin_catalog.h"
#include "tests/recognizers/scene_builder.h"
#include "tests/search/bundled_library.h"

using Eigen::Vector3d;
using fclass::Connection;

namespace {

using fclass::test::bundledLibrary;

/// A chair in the object frame: a 0.42 × 0.40 m seat at 0.45 m, legs 3 cm thick at its
/// corners (`legs` of the four: 0 front-left, 1 front-right, 2 back-right, 3 back-left),
/// and a back support standing on the seat's rear edge. Returns the builder.
fclass::test::SceneBuilder chairScene(const std::vector<int>& legs, bool back = true) {
  fclass::test::SceneBuilder b;
  const double h = 0.45, hx = 0.19, hy = 0.18;
  const int seat = b.plate({0, 0, h}, Vector3d::UnitX(), 0.42, Vector3d::UnitY(), 0.40);
  const Vector3d corners[4] = {{-hx, -hy, 0}, {hx, -hy, 0}, {hx, hy, 0}, {-hx, hy, 0}};
  for (int l : legs) {
    const int leg = b.stick(corners[l], corners[l] + Vector3d(0, 0, h - 0.01), 0.03);
    b.relate(seat, leg, l >= 2 ? Connection::kOccluded : Connection::kConnected);
  }
  if (back) {
    const int back_id =
        b.plate({0, 0.2, h + 0.22}, Vector3d::UnitX(), 0.40, Vector3d::UnitZ(), 0.40);
    b.relate(seat, back_id, Connection::kConnected);
  }
  return b;
}

fclass::ClassResult verify(const std::string& cls, const fclass::SegmentedScan& scan,
                           fclass::SearchOptions options = {}) {
  const fclass::ClassModel* model = bundledLibrary().findClass(cls);
  REQUIRE(model != nullptr);
  return fclass::verifyClass(*model, bundledLibrary(), fclass::builtinCatalog(), scan, nullptr,
                             options);
}

const fclass::PartAssignment& assignment(const fclass::ClassResult& r, const std::string& part) {
  for (const auto& a : r.parts)
    if (a.part == part) return a;
  FAIL("no part " << part);
  return r.parts.front();
}

}  // namespace

TEST_CASE("a four-legged chair with a back is verified as a chair, part by part") {
  auto b = chairScene({0, 1, 2, 3});
  const fclass::ClassResult r = verify("chair", b.scan);
  INFO(r.reason);
  REQUIRE(r.verdict == fclass::Verdict::kAccepted);
  CHECK(r.grade > r.threshold);
  CHECK(assignment(r, "seat").hypothesis.primitives == std::vector<int>{0});
  CHECK(assignment(r, "support_to_ground").hypothesis.primitives == std::vector<int>{1, 2, 3, 4});
  CHECK(assignment(r, "support_to_ground").hypothesis.pattern == "four_legs");
  CHECK(assignment(r, "back_support").found);
  CHECK(assignment(r, "back_support").hypothesis.primitives == std::vector<int>{5});
  CHECK(r.posterior > 0.9);
  CHECK(r.stats.recognizer_calls >= 3);
}

TEST_CASE("a chair missing a leg is not a chair: no stable support for the seat") {
  auto b = chairScene({0, 1, 2});
  const fclass::ClassResult r = verify("chair", b.scan);
  CHECK(r.verdict == fclass::Verdict::kRejected);
  CHECK(r.grade == 0.0);
  INFO(r.reason);
  CHECK(r.reason.rfind("support_to_ground: ", 0) == 0);
}

TEST_CASE("a stool (three legs under a round seat, no back) is a chair") {
  fclass::test::SceneBuilder b;
  const double h = 0.5;
  const int seat = b.plate({0, 0, h}, Vector3d::UnitX(), 0.35, Vector3d::UnitY(), 0.35);
  for (int k = 0; k < 3; ++k) {
    const double a = 2 * M_PI * k / 3 + 0.3;
    const Vector3d foot(0.14 * std::cos(a), 0.14 * std::sin(a), 0);
    b.relate(seat, b.stick(foot, foot + Vector3d(0, 0, h - 0.01), 0.03), Connection::kConnected);
  }
  const fclass::ClassResult r = verify("chair", b.scan);
  INFO(r.reason);
  REQUIRE(r.verdict == fclass::Verdict::kAccepted);
  CHECK(assignment(r, "support_to_ground").hypothesis.pattern == "three_legs");
  CHECK_FALSE(assignment(r, "back_support").found);
}

TEST_CASE("clutter sticks on the floor do not change the verdict, and the repository memoizes") {
  auto b = chairScene({0, 1, 2, 3});
  for (int k = 0; k < 5; ++k) {
    const Vector3d a(0.8 + 0.1 * k, -0.5, 0.01);
    b.stick(a, a + Vector3d(0.15, 0.05, 0), 0.008);
  }
  const fclass::ClassResult r = verify("chair", b.scan);
  INFO(r.reason);
  REQUIRE(r.verdict == fclass::Verdict::kAccepted);
  CHECK(assignment(r, "support_to_ground").hypothesis.primitives == std::vector<int>{1, 2, 3, 4});
  // every recognizer call is counted with what the search estimated for it
  size_t calls = 0, hypotheses = 0;
  for (const auto& [id, w] : r.stats.recognizers) {
    INFO(id);
    CHECK(w.accepted <= w.hypotheses);
    CHECK(w.estimated_work > 0);
    CHECK(w.seconds >= 0);
    calls += w.calls;
    hypotheses += w.hypotheses;
  }
  CHECK(calls == r.stats.recognizer_calls);
  CHECK(hypotheses == r.stats.hypotheses);
  const fclass::RecognizerWork& legs = r.stats.recognizers.at("support_to_ground");
  CHECK(legs.calls == 1);
  // the estimate counts, under every pattern, the sets of the four legs the seat's cue
  // leaves (the clutter lies far below the seat) and the body below the seat: 10 (four
  // legs 1, three legs 4, a leg with a base 4, the body 1; with four legs seen no set
  // takes a hidden one), as many as proposed, two stable: the four legs, and the body of
  // the front legs and the rear ones seen behind the seat
  CHECK(legs.estimated_hypotheses == 10);
  CHECK(legs.hypotheses == 10);
  CHECK(legs.accepted == 2);
  CHECK(legs.estimated_work == 3);
}

TEST_CASE("both part orderings find the chair, and the budget makes the verdict undecided") {
  auto b = chairScene({0, 1, 2, 3});
  fclass::SearchOptions arbitrary;
  arbitrary.ordering = fclass::PartOrdering::kArbitrary;
  const fclass::ClassResult a = verify("chair", b.scan, arbitrary);
  CHECK(a.verdict == fclass::Verdict::kAccepted);
  CHECK(a.explored_order == std::vector<std::string>{"seat", "back_support", "support_to_ground"});

  fclass::SearchOptions tiny;
  tiny.max_expansions = 2;
  const fclass::ClassResult u = verify("chair", b.scan, tiny);
  CHECK(u.verdict == fclass::Verdict::kUndecided);
  CHECK(u.reason == "search budget of 2 expansions exhausted");
}

TEST_CASE("a chair scene is no mug: no container") {
  auto b = chairScene({0, 1, 2, 3});
  const fclass::ClassResult r = verify("mug", b.scan);
  CHECK(r.verdict == fclass::Verdict::kRejected);
  INFO(r.reason);
  CHECK(r.reason.rfind("container: no hypothesis", 0) == 0);
}

namespace {

/// A random furniture-like part set: a top at 0.3–0.9 m of random size and tilt (one
/// plate, or two boards side by side), sometimes a board 4 cm under it and a shelf
/// lower down, up to four sticks standing near its corners (most reaching it),
/// sometimes a plate standing on its rear edge, up to five small plates (the fragments
/// a real scan breaks into) and up to three loose sticks; the top's adjacencies to the
/// sticks are connected or occluded at random.
fclass::test::SceneBuilder randomPartSet(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  fclass::test::SceneBuilder b;
  const double h = 0.3 + 0.6 * u(rng), sx = 0.3 + 0.9 * u(rng), sy = 0.3 + 0.6 * u(rng);
  const double tilt = (u(rng) - 0.5) * 0.3;
  const Vector3d across(0, std::cos(tilt), std::sin(tilt));
  if (u(rng) < 0.3)  // a board 4 cm under the top (a drawer, an apron), listed before it
    b.plate({0, 0, h - 0.04}, Vector3d::UnitX(), 0.6 * sx, Vector3d::UnitY(), 0.6 * sy);
  int top = -1;
  if (u(rng) < 0.4) {  // a top of two boards side by side, 1 cm apart
    top = b.plate({0, -0.25 * sy - 0.005, h}, Vector3d::UnitX(), sx, across, 0.5 * sy - 0.01);
    const int other =
        b.plate({0, 0.25 * sy + 0.005, h}, Vector3d::UnitX(), sx, across, 0.5 * sy - 0.01);
    b.relate(top, other, Connection::kConnected, 0.01);
  } else {
    top = b.plate({0, 0, h}, Vector3d::UnitX(), sx, across, sy);
  }
  if (u(rng) < 0.3)  // a shelf between the legs
    b.plate({0, 0, 0.3 * h}, Vector3d::UnitX(), 0.8 * sx, Vector3d::UnitY(), 0.8 * sy);
  const int legs = u(rng) < 0.6 ? 4 : int(u(rng) * 4);
  for (int l = 0; l < legs; ++l) {
    const double x = (l % 2 ? 0.45 : -0.45) * sx * (0.8 + 0.3 * u(rng));
    const double y = (l / 2 ? 0.45 : -0.45) * sy * (0.8 + 0.3 * u(rng));
    const double len = h - 0.01 - 0.15 * h * u(rng) * u(rng);
    const int leg = b.stick({x, y, 0.02 * u(rng)}, {x, y, len}, 0.02 + 0.03 * u(rng));
    if (u(rng) < 0.8)
      b.relate(top, leg, u(rng) < 0.5 ? Connection::kConnected : Connection::kOccluded);
  }
  if (u(rng) < 0.5) {
    const double bh = 0.2 + 0.4 * u(rng);
    const int back =
        b.plate({0, 0.5 * sy, h + 0.5 * bh}, Vector3d::UnitX(), sx * 0.9, Vector3d::UnitZ(), bh);
    b.relate(top, back, Connection::kConnected);
  }
  const int fragments = int(u(rng) * 6);  // small plates: what a real scan breaks into
  for (int k = 0; k < fragments; ++k)
    b.plate({u(rng) - 0.5, u(rng) - 0.5, 0.05 + 0.8 * u(rng)}, Vector3d::UnitX(),
            0.08 + 0.1 * u(rng), u(rng) < 0.5 ? Vector3d::UnitY() : Vector3d::UnitZ(),
            0.06 + 0.1 * u(rng));
  const int loose = int(u(rng) * 4);
  for (int k = 0; k < loose; ++k) {
    const Vector3d a(u(rng) - 0.5, u(rng) - 0.5, 0.01 + 0.5 * u(rng));
    b.stick(a, a + Vector3d(0.3 * u(rng), 0.3 * u(rng), 0.4 * u(rng)), 0.01 + 0.02 * u(rng));
  }
  return b;
}

}  // namespace

TEST_CASE("on random part sets both orderings give every class the same verdict") {
  std::mt19937 rng(20261222);
  fclass::SearchOptions probabilistic, arbitrary;
  arbitrary.ordering = fclass::PartOrdering::kArbitrary;
  int accepted = 0, compared = 0;
  for (int scene = 0; scene < 150; ++scene) {
    auto b = randomPartSet(rng);
    for (const fclass::ClassModel& model : bundledLibrary().classes) {
      const fclass::ClassResult p = verify(model.name, b.scan, probabilistic);
      const fclass::ClassResult a = verify(model.name, b.scan, arbitrary);
      if (p.verdict == fclass::Verdict::kUndecided || a.verdict == fclass::Verdict::kUndecided)
        continue;
      INFO("scene " << scene << ", class " << model.name << ": " << p.reason << " / " << a.reason);
      CHECK(p.verdict == a.verdict);
      ++compared;
      accepted += p.verdict == fclass::Verdict::kAccepted ? 1 : 0;
    }
  }
  // The sets are varied enough to exercise both outcomes.
  CHECK(compared >= 1500);
  CHECK(accepted >= 20);
  CHECK(accepted <= compared - 1000);
}

TEST_CASE("an upright rod alone is no umbrella: the canopy is what shelters") {
  fclass::test::SceneBuilder b;
  b.stick({0, 0, 0.02}, {0, 0, 0.9}, 0.05);  // a lamp's stem, a closed parasol's pole
  const fclass::ClassResult r = verify("umbrella", b.scan);
  CHECK(r.verdict == fclass::Verdict::kRejected);
  CHECK(r.reason.rfind("canopy: no hypothesis", 0) == 0);
}

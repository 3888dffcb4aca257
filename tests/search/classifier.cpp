// The classifier's choice among accepted classes.
#include "engine/search/classifier.h"

#include <catch2/catch.hpp>

#include "engine/recognizers/builtin_catalog.h"
#include "tests/recognizers/scene_builder.h"
#include "tests/search/bundled_library.h"

using Eigen::Vector3d;

namespace {

using fclass::test::bundledLibrary;

/// The result of class id `name` ("chair", "chair/sofa").
const fclass::ClassResult& resultOf(const fclass::Classification& c, const std::string& name) {
  for (const fclass::ClassResult& r : c.classes)
    if (r.id() == name) return r;
  FAIL("no result for " << name);
  return c.classes.front();
}

/// A surface of `length` x `width` m at height `h` on four legs of `leg` m diameter,
/// `inset` m in from its corners.
fclass::SegmentedScan legged(double length, double width, double h, double inset = 0.05,
                             double leg = 0.04) {
  fclass::test::SceneBuilder b;
  const int top = b.plate({0, 0, h}, Vector3d::UnitX(), length, Vector3d::UnitY(), width);
  for (double x : {-length / 2 + inset, length / 2 - inset})
    for (double y : {-width / 2 + inset, width / 2 - inset}) {
      const int stick = b.stick({x, y, 0}, {x, y, h - 0.01}, leg);
      b.relate(top, stick, fclass::Connection::kConnected);
    }
  return b.scan;
}

/// A stool: 0.45 x 0.45 m seat at 0.46 m on four 3 cm legs 0.2 m from its centre.
fclass::SegmentedScan stool() { return legged(0.45, 0.45, 0.46, 0.025, 0.03); }

fclass::Classification classifyWith(const fclass::SegmentedScan& scan,
                                    const fclass::SearchOptions& options = {}) {
  return fclass::classify(bundledLibrary(), fclass::builtinCatalog(), scan, nullptr, options);
}

}  // namespace

TEST_CASE("a backless seat that is also a small table top is a chair: it found room to sit") {
  const fclass::SegmentedScan scan = stool();
  const fclass::Classification r = classifyWith(scan);
  const fclass::ClassResult& chair = resultOf(r, "chair");
  // a top at 0.46 m is a low table's (a coffee table's): the main description wants
  // working height
  const fclass::ClassResult& table = resultOf(r, "table/low");
  CHECK(resultOf(r, "table").reason ==
        "top: no hypothesis (best rejected: height_above_ground = 0.460 m outside "
        "trapezoid[0.58, 0.66, 0.85, 1.1] m)");
  INFO(chair.reason << " / " << table.reason);
  REQUIRE(chair.verdict == fclass::Verdict::kAccepted);
  REQUIRE(table.verdict == fclass::Verdict::kAccepted);
  // the room-for-sitter test, its space unknown here, lowers the chair's grade below the
  // table's: the grade alone would call the stool a table
  CHECK(chair.grade == Approx(0.823).margin(0.001));
  CHECK(table.grade == Approx(0.932).margin(0.001));
  CHECK(r.best == "chair");
}

TEST_CASE("interleaved, the stool is still a chair and the classes that cannot outrank it stop") {
  const fclass::SegmentedScan scan = stool();
  const fclass::Classification seq = classifyWith(scan);
  fclass::SearchOptions o;
  o.interleave = true;
  const fclass::Classification il = classifyWith(scan, o);
  CHECK(il.best == "chair");
  CHECK(il.best == seq.best);
  const fclass::ClassResult& table = resultOf(il, "table/low");
  CHECK(table.verdict == fclass::Verdict::kUndecided);
  CHECK(table.reason ==
        "interleaving stopped it after 0 expansions: chair is accepted with 2 functional parts "
        "and 1 whole-object test, at least as much as this class can explain with 2 functional "
        "parts and 0 whole-object tests");
  // every class that ran to the end has the verdict and grade of the sequential run
  for (const fclass::ClassResult& r : il.classes) {
    if (r.verdict == fclass::Verdict::kUndecided) continue;
    INFO(r.id());
    CHECK(verdictName(r.verdict) == std::string(verdictName(resultOf(seq, r.id()).verdict)));
    CHECK(r.grade == resultOf(seq, r.id()).grade);
  }
  // the seat for several sitters finds no seat here: one more expansion either way
  CHECK(resultOf(seq, "chair/sofa").reason ==
        "seat: no hypothesis (best rejected: area = 0.2025 m2 outside trapezoid[0.3, 0.45, 2, "
        "3] m2)");
  // the low table's and the bench's descriptions run to the end sequentially, and the
  // bench's (as able as the chair to explain the stool) interleaved too
  CHECK(seq.stats.expansions == 24);
  CHECK(il.stats.expansions == 14);
}

TEST_CASE("with the class index, a class whose required part has no candidate is not searched") {
  const fclass::SegmentedScan scan = stool();
  fclass::SearchOptions o;
  o.class_index = true;
  const fclass::Classification indexed = classifyWith(scan, o);
  const fclass::Classification seq = classifyWith(scan);
  const fclass::ClassResult& mug = resultOf(indexed, "mug");
  CHECK(mug.verdict == fclass::Verdict::kRejected);
  CHECK(mug.reason ==
        "skipped by the class index: container has no candidate (the container recognizer "
        "counts containers the segmentation found (with a seen aperture where one is "
        "required), and cylindrical or conical parts: none)");
  CHECK(mug.stats.expansions == 0);
  CHECK(resultOf(seq, "mug").verdict == fclass::Verdict::kRejected);
  CHECK(indexed.best == "chair");
  CHECK(indexed.stats.expansions == 19);
}

TEST_CASE("a body-long surface at bed height is a bed: no table is that low and that long") {
  const fclass::Classification r = classifyWith(legged(1.95, 1.0, 0.5));
  CHECK(resultOf(r, "table").reason ==
        "top: no hypothesis (best rejected: height_above_ground = 0.500 m outside "
        "trapezoid[0.58, 0.66, 0.85, 1.1] m)");
  CHECK(resultOf(r, "table/low").reason ==
        "top: no hypothesis (best rejected: area = 1.9500 m2 outside trapezoid[0.1, 0.15, 1.3, "
        "1.8] m2)");
  CHECK(resultOf(r, "bed").verdict == fclass::Verdict::kAccepted);
  CHECK(r.best == "bed");
}

TEST_CASE("the same surface at dining height, and a coffee table's, are tables") {
  const fclass::Classification dining = classifyWith(legged(1.95, 1.0, 0.75));
  CHECK(dining.best == "table");
  CHECK(dining.best_variant == "");
  CHECK(resultOf(dining, "table").verdict == fclass::Verdict::kAccepted);
  const fclass::Classification coffee = classifyWith(legged(1.2, 0.6, 0.45));
  CHECK(coffee.best == "table");
  CHECK(coffee.best_variant == "low");
  CHECK(resultOf(coffee, "table/low").verdict == fclass::Verdict::kAccepted);
}

TEST_CASE("a long surface as shallow as a seat at sitting height is a bench") {
  // 1.2 x 0.4 m at 0.45 m: a coffee table's height, a bench's depth (coffee tables are
  // 0.5 m deep or more: the 1.2 x 0.6 m surface above stays a low table)
  const fclass::Classification r = classifyWith(legged(1.2, 0.4, 0.45));
  CHECK(resultOf(r, "chair").reason ==
        "seat: no hypothesis (best rejected: length = 1.200 m outside trapezoid[0.25, 0.33, "
        "0.75, 0.9] m)");
  CHECK(resultOf(r, "chair/bench").verdict == fclass::Verdict::kAccepted);
  CHECK(resultOf(r, "table/low").verdict == fclass::Verdict::kAccepted);
  // both found a surface and its support; the bench also found room to sit
  CHECK(r.best == "chair");
  CHECK(r.best_variant == "bench");
}

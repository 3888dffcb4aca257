// The recognizer interface: registry completeness, hypothesis ordering and grading.
#include "engine/recognizers/recognizer.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "engine/recognizers/builtin_catalog.h"
#include "engine/recognizers/hypothesis_builder.h"
#include "engine/relations/relation.h"
#include "tests/recognizers/scene_builder.h"

using Catch::Detail::Approx;
using namespace fclass;

TEST_CASE("recognizers: every declared component is implemented and registered") {
  const Catalog& cat = builtinCatalog();
  CHECK(recognizerImpls().ids() == cat.recognizers.ids());
  CHECK(relationImpls().ids() == cat.relations.ids());
  CHECK(wholeObjectTestImpls().ids() == cat.tests.ids());
  for (const auto& reg : {&cat.recognizers, &cat.relations, &cat.tests})
    for (const auto& [id, spec] : *reg) {
      INFO(id);
      CHECK(spec.implemented);
    }
  for (const auto& [id, impl] : recognizerImpls()) {
    CHECK(impl.id == id);
    CHECK(impl.propose != nullptr);
    CHECK(impl.estimateCount != nullptr);
  }
}

TEST_CASE("recognizers: the grade combines the pattern prior and the property grades") {
  const DesignPattern p = test::pattern("x", "r", 0.2, {});
  HypothesisBuilder b({3, 1}, p, 1, 0.25);
  CHECK(b.measure("a", 0.5, Distribution::trapezoid(0, 1, 2, 3)));  // grade 0.5
  CHECK(b.measure("b", 1.5, Distribution::uniform(1, 2)));          // grade 1
  CHECK(b.factor("c", 0.125, "unused"));                            // grade 0.125
  const Hypothesis h = b.finish();
  CHECK(h.primitives == std::vector<int>{1, 3});
  CHECK(h.conformance == Approx(std::cbrt(0.5 * 1 * 0.125)));
  CHECK(h.grade == Approx(0.5 * std::cbrt(0.0625)));
  CHECK(h.accepted());

  HypothesisBuilder r({2}, p, 0, 1.0);
  CHECK_FALSE(r.measure("height", 0.9, Distribution::uniform(0.3, 0.6, Dimension::kLength)));
  CHECK_FALSE(r.require(false, "later reasons do not replace the first"));
  const Hypothesis rej = r.finish();
  CHECK(rej.grade == 0.0);
  CHECK(rej.rejection == "height = 0.900 m outside uniform[0.3, 0.6] m");
}

TEST_CASE("recognizers: hypotheses are sorted best first, ties by pattern then parts") {
  auto make = [](std::vector<int> parts, int rank, double grade, bool ok) {
    Hypothesis h;
    h.primitives = std::move(parts);
    h.pattern_rank = rank;
    h.grade = ok ? grade : 0;
    if (!ok) h.rejection = "no";
    return h;
  };
  const std::vector<Hypothesis> out =
      finishHypotheses({make({5}, 1, 0.7, true), make({1}, 0, 0, false), make({4}, 1, 0.9, true),
                        make({2}, 1, 0.7, true), make({3}, 0, 0.7, true)});
  std::vector<int> order;
  for (const Hypothesis& h : out) order.push_back(h.primitives[0]);
  CHECK(order == std::vector<int>{4, 3, 2, 5, 1});
}

TEST_CASE("recognizers: relative priors put the most popular pattern at 1") {
  const DesignPattern a = test::pattern("a", "r", 0.45, {}), b = test::pattern("b", "r", 0.2, {});
  const std::vector<double> rel = relativePriors({&a, &b});
  CHECK(rel[0] == Approx(1.0));
  CHECK(rel[1] == Approx(0.2 / 0.45));
}

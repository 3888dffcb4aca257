// The classifier's choice among accepted classes.
#include "engine/search/classifier.h"

#include <catch2/catch.hpp>

#include "engine/recognizers/builtin_catalog.h"
#include "tests/recognizers/scene_builder.h"
#include "tests/search/bundled_library.h"

using Eigen::Vector3d;

namespace {

using fclass::test::bundledLibrary;

const fclass::ClassResult& resultOf(const fclass::Classification& c, const std::string& name) {
  for (const fclass::ClassResult& r : c.classes)
    if (r.class_name == name) return r;
  FAIL("no result for " << name);
  return c.classes.front();
}

}  // namespace

TEST_CASE("a backless seat that is also a small table top is a chair: it found room to sit") {
  // A stool: a 0.45 x 0.45 m seat at 0.46 m on four legs, nothing above it.
  fclass::test::SceneBuilder b;
  const double h = 0.46, c = 0.2;
  const int seat = b.plate({0, 0, h}, Vector3d::UnitX(), 0.45, Vector3d::UnitY(), 0.45);
  for (double x : {-c, c})
    for (double y : {-c, c}) {
      const int leg = b.stick({x, y, 0}, {x, y, h - 0.01}, 0.03);
      b.relate(seat, leg, fclass::Connection::kConnected);
    }
  const fclass::Classification r = fclass::classify(bundledLibrary(), fclass::builtinCatalog(),
                                                    b.scan, nullptr, fclass::SearchOptions{});
  const fclass::ClassResult& chair = resultOf(r, "chair");
  const fclass::ClassResult& table = resultOf(r, "table");
  INFO(chair.reason << " / " << table.reason);
  REQUIRE(chair.verdict == fclass::Verdict::kAccepted);
  REQUIRE(table.verdict == fclass::Verdict::kAccepted);
  // the room-for-sitter test, its space unknown here, lowers the chair's grade below the
  // table's: the grade alone would call the stool a table
  CHECK(chair.grade == Approx(0.823).margin(0.001));
  CHECK(table.grade == Approx(0.867).margin(0.001));
  CHECK(r.best == "chair");
}

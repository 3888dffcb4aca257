// The class index: which classes cannot hold on a scan, and the order to try the others.
#include "engine/search/class_index.h"

#include <catch2/catch.hpp>

#include "tests/recognizers/scene_builder.h"
#include "tests/search/bundled_library.h"

using Eigen::Vector3d;

namespace {

/// "name:max_parts/tests" per entry in the index's order, "!" marking impossible ones.
std::string summary(const std::vector<fclass::ClassIndexEntry>& index) {
  std::string out;
  for (const fclass::ClassIndexEntry& e : index)
    out += (out.empty() ? "" : " ") + e.model->id() + ":" + std::to_string(e.max_parts) + "/" +
           std::to_string(e.tests) + (e.impossible.empty() ? "" : "!");
  return out;
}

}  // namespace

TEST_CASE("the class index tries the classes that can explain more parts first") {
  // A plate on four sticks standing on the ground.
  fclass::test::SceneBuilder b;
  const int seat = b.plate({0, 0, 0.46}, Vector3d::UnitX(), 0.45, Vector3d::UnitY(), 0.45);
  for (double x : {-0.2, 0.2})
    for (double y : {-0.2, 0.2})
      b.relate(seat, b.stick({x, y, 0}, {x, y, 0.45}, 0.03), fclass::Connection::kConnected);
  const auto index = fclass::indexClasses(fclass::test::bundledLibrary(), b.scan, nullptr, true);
  CHECK(summary(index) ==
        "airplane:4/2! chair:3/1 chair/bench:3/1 chair/sofa:3/1 rolling_pin:3/1 bed:3/0 "
        "umbrella:2/1 bag:2/0! "
        "hanger:2/0 mug:2/0! table:2/0 table/low:2/0 plate:1/2 plate/rim:1/2! glass:1/1!");
  // the wings are a pair of plates or flat strips; there is one plate, the sticks are round
  CHECK(index[0].impossible ==
        "skipped by the class index: wings has no candidate (the off_ground_support recognizer "
        "counts pairs of plates and flat strips: none)");
  CHECK(index[1].impossible.empty());
  const auto no_tests =
      fclass::indexClasses(fclass::test::bundledLibrary(), b.scan, nullptr, false);
  // without whole-object tests only the part counts order them (then the name)
  CHECK(summary(no_tests) ==
        "airplane:4/0! bed:3/0 chair:3/0 chair/bench:3/0 chair/sofa:3/0 rolling_pin:3/0 bag:2/0! "
        "hanger:2/0 "
        "mug:2/0! table:2/0 table/low:2/0 umbrella:2/0 glass:1/0! plate:1/0 plate/rim:1/0!");
}

TEST_CASE("the class index finds the classes a scan without sticks cannot hold") {
  // One upright cylinder: no stick, no plate.
  fclass::test::SceneBuilder b;
  b.cylinder({0, 0, 0}, 0.04, 0.1);
  const auto index =
      fclass::indexClasses(fclass::test::bundledLibrary(), b.scan, nullptr, true, {"chair", "mug"});
  // "chair" selects the class's every variant
  REQUIRE(index.size() == 4);
  CHECK(summary(index) == "chair:3/1! chair/bench:3/1! chair/sofa:3/1! mug:2/0!");
  CHECK(index[0].impossible ==
        "skipped by the class index: support_to_ground has no candidate (the support_to_ground "
        "recognizer counts sticks reaching the ground (for n legs: sets of them), blobs and "
        "surfaces with a connected part (the body below): none)");
  // a cylinder is not a container with a seen opening, which the mug requires
  CHECK(index[3].impossible ==
        "skipped by the class index: container has no candidate (the container recognizer "
        "counts containers the segmentation found (with a seen aperture where one is "
        "required), and cylindrical or conical parts: none)");
}

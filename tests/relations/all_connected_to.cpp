// all_connected_to, similar_size (also of a part the view cuts off), above and clear_above
// on constructed parts.
#include "engine/relations/all_connected_to.h"

#include <catch2/catch.hpp>

#include "engine/relations/above.h"
#include "engine/relations/clear_above.h"
#include "engine/relations/similar_size.h"
#include "tests/recognizers/scene_builder.h"

using Catch::Detail::Approx;
using namespace fclass;

TEST_CASE("all_connected_to: every other part must touch the hub") {
  test::SceneBuilder s;
  const int body = s.stick({-0.2, 0, 0.1}, {0.2, 0, 0.1}, 0.04);
  const int left =
      s.plate({0, 0.145, 0.1}, Eigen::Vector3d::UnitY(), 0.25, Eigen::Vector3d::UnitX(), 0.08);
  const int right =
      s.plate({0, -0.145, 0.1}, Eigen::Vector3d::UnitY(), 0.25, Eigen::Vector3d::UnitX(), 0.08);
  const int loose =
      s.plate({0, 0.6, 0.1}, Eigen::Vector3d::UnitY(), 0.1, Eigen::Vector3d::UnitX(), 0.08);
  const ParamSet params = ParamSet::defaults(allConnectedToSpec().params);
  const RelationImpl impl = allConnectedToImpl();
  RelationResult r = impl.evaluate({s.scan, params, {{body}}, nullptr, {{left, right}, {}}});
  CHECK(r.holds);
  CHECK(r.value == 1);
  r = impl.evaluate({s.scan, params, {{body}}, nullptr, {{left}, {right}, {loose}}});
  CHECK_FALSE(r.holds);
  CHECK(r.reason.rfind("parts [3] are not connected to the hub: closest points", 0) == 0);
}

TEST_CASE("similar_size and above") {
  test::SceneBuilder s;
  const int a =
      s.plate({0, 0, 0.1}, Eigen::Vector3d::UnitY(), 0.25, Eigen::Vector3d::UnitX(), 0.08);
  const int b = s.plate({0, 1, 0.3}, Eigen::Vector3d::UnitY(), 0.2, Eigen::Vector3d::UnitX(), 0.08);
  const int c =
      s.plate({0, 2, 0.1}, Eigen::Vector3d::UnitY(), 0.05, Eigen::Vector3d::UnitX(), 0.04);
  const ParamSet sp = ParamSet::defaults(similarSizeSpec().params);
  RelationResult r = similarSizeImpl().evaluate({s.scan, sp, {{a}, {b}}});
  CHECK(r.holds);
  CHECK(r.value == Approx(1.25));
  r = similarSizeImpl().evaluate({s.scan, sp, {{a}, {c}}});
  CHECK_FALSE(r.holds);
  CHECK(r.reason == "size ratio 10.00 (at most 1.60)");
  const ParamSet ap = ParamSet::defaults(aboveSpec().params);
  CHECK(aboveImpl().evaluate({s.scan, ap, {{b}, {a}}}).holds);
  r = aboveImpl().evaluate({s.scan, ap, {{a}, {b}}});
  CHECK_FALSE(r.holds);
  CHECK(r.value == Approx(-0.2));
}

TEST_CASE("similar_size: a part the view cuts off behind another is compared by its width") {
  // a roller along x with a handle at each end; the right one is seen only 3 cm past the
  // roller's end, 5 cm farther from the sensor (at y = -1.5 m) than the roller's axis:
  // the roller hides the rest of it
  test::SceneBuilder s;
  const int roller = s.stick({-0.15, 0, 0.05}, {0.15, 0, 0.05}, 0.06);
  const int left = s.stick({-0.25, 0, 0.05}, {-0.16, 0, 0.05}, 0.025);
  const int right = s.stick({0.17, 0.05, 0.05}, {0.20, 0.05, 0.05}, 0.025);
  const ParamSet sp = ParamSet::defaults(similarSizeSpec().params);
  RelationResult r = similarSizeImpl().evaluate({s.scan, sp, {{left}, {right}}});
  CHECK_FALSE(r.holds);
  CHECK(r.reason == "size ratio 3.00 (at most 1.60)");
  s.relate(roller, right, Connection::kOccluded, 0.02);
  for (PartRelation& rel : s.scan.relations)
    if (rel.b == right) rel.contact = Eigen::Vector3d(0.16, 0.025, 0.05);
  r = similarSizeImpl().evaluate({s.scan, sp, {{left}, {right}}});
  CHECK(r.holds);
  // (the octagonal rings' principal widths differ by 1 %)
  CHECK(r.value == Approx(1.0).margin(0.02));
  CHECK(r.reason ==
        "width ratio 1.01 (at most 1.60; the smaller, seen 3.00 times smaller, is cut off by "
        "the view)");
  // the same handle in front of the roller's end (nearer the sensor) is seen whole
  test::SceneBuilder front;
  front.stick({-0.15, 0, 0.05}, {0.15, 0, 0.05}, 0.06);
  const int l2 = front.stick({-0.25, 0, 0.05}, {-0.16, 0, 0.05}, 0.025);
  const int r2 = front.stick({0.17, -0.05, 0.05}, {0.20, -0.05, 0.05}, 0.025);
  front.relate(0, r2, Connection::kOccluded, 0.02);
  for (PartRelation& rel : front.scan.relations)
    if (rel.b == r2) rel.contact = Eigen::Vector3d(0.16, -0.025, 0.05);
  r = similarSizeImpl().evaluate({front.scan, sp, {{l2}, {r2}}});
  CHECK_FALSE(r.holds);
  CHECK(r.reason == "size ratio 3.00 (at most 1.60)");
}

TEST_CASE("clear_above: a plate with something standing on it is not clear") {
  test::SceneBuilder s;
  const int dish =
      s.plate({0, 0, 0.01}, Eigen::Vector3d::UnitX(), 0.25, Eigen::Vector3d::UnitY(), 0.25);
  ParamSet params = ParamSet::defaults(clearAboveSpec().params);
  test::setNumber(params, "height", 0.05);
  RelationResult r = clearAboveImpl().evaluate({s.scan, params, {{dish}}});
  CHECK(r.holds);
  CHECK(r.grade == Approx(0.5));
  // the top of a small box standing on it, 3 cm above
  s.plate({0, 0, 0.04}, Eigen::Vector3d::UnitX(), 0.1, Eigen::Vector3d::UnitY(), 0.1, 0.004);
  r = clearAboveImpl().evaluate({s.scan, params, {{dish}}});
  CHECK_FALSE(r.holds);
  CHECK(r.reason.rfind("blocked above: ", 0) == 0);
}

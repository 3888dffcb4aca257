// explains_object: the found parts must hold most of the object's part points.
#include "engine/relations/explains_object.h"

#include <catch2/catch.hpp>
#include <cstdio>

#include "tests/recognizers/scene_builder.h"

using Catch::Detail::Approx;
using namespace fclass;

TEST_CASE("explains_object: a lone stick explains a stick, not a stool") {
  test::SceneBuilder s;
  const int seat =
      s.plate({0, 0, 0.45}, Eigen::Vector3d::UnitX(), 0.4, Eigen::Vector3d::UnitY(), 0.4);
  const int leg = s.stick({0.17, 0.17, 0}, {0.17, 0.17, 0.44}, 0.03);
  const size_t seat_points = s.scan.parts[seat].point_indices.size();
  const size_t leg_points = s.scan.parts[leg].point_indices.size();
  REQUIRE(seat_points > leg_points);
  const ParamSet params = ParamSet::defaults(explainsObjectSpec().params);  // 60%
  const RelationImpl impl = explainsObjectImpl();
  // the leg alone: the seat is left over
  RelationResult r = impl.evaluate({s.scan, params, {{leg}}});
  CHECK_FALSE(r.holds);
  const double leg_fraction = double(leg_points) / double(seat_points + leg_points);
  CHECK(r.value == Approx(leg_fraction));
  char expected[120];
  std::snprintf(expected, sizeof expected,
                "the found parts hold %.0f%% of the object's part points (at least 60%%)",
                100 * leg_fraction);
  CHECK(r.reason == expected);
  // the leg with the seat as another found part: everything is explained
  r = impl.evaluate({s.scan, params, {{leg}}, nullptr, {{seat}}});
  CHECK(r.holds);
  CHECK(r.value == Approx(1.0));
  // parts of clutter clusters are not the object: the leg alone in cluster 0 is all of it
  s.scan.part_cluster[seat] = 1;
  r = impl.evaluate({s.scan, params, {{leg}}});
  CHECK(r.holds);
  CHECK(r.value == Approx(1.0));
}

// The two stability tests on hand-made polygons.
#include "engine/relations/stability.h"

#include <catch2/catch.hpp>

using Catch::Detail::Approx;
using namespace fclass;

namespace {
std::vector<Eigen::Vector2d> grid(double half, int n) {
  std::vector<Eigen::Vector2d> g;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      g.emplace_back(-half + 2 * half * (i + 0.5) / n, -half + 2 * half * (j + 0.5) / n);
  return g;
}
}  // namespace

TEST_CASE("stability: a square of connections under a square part is stable") {
  const std::vector<Eigen::Vector2d> legs = {{-0.2, -0.2}, {0.2, -0.2}, {0.2, 0.2}, {-0.2, 0.2}};
  const StabilityResult r = assessStability(legs, {}, {0, 0}, grid(0.2, 10), 0.0, 0.6);
  CHECK(r.stable);
  CHECK(r.centre_margin == Approx(0.2));
  CHECK(r.support_fraction == Approx(1.0));
  CHECK(r.connection_area == Approx(0.16));
}

TEST_CASE("stability: each test fails with its reason") {
  const std::vector<Eigen::Vector2d> line = {{-0.2, 0}, {0, 0}, {0.2, 0}};
  CHECK(assessStability(line, {}, {0, 0}, grid(0.2, 10), 0.0, 0.6).reason ==
        "the connection points are collinear: their polygon has no area");
  const std::vector<Eigen::Vector2d> side = {{0.1, -0.2}, {0.2, -0.2}, {0.2, 0.2}, {0.1, 0.2}};
  const StabilityResult off = assessStability(side, {}, {0, 0}, grid(0.2, 10), 0.0, 0.6);
  CHECK_FALSE(off.stable);
  CHECK(off.centre_margin == Approx(-0.1));
  const std::vector<Eigen::Vector2d> small = {
      {-0.05, -0.05}, {0.05, -0.05}, {0.05, 0.05}, {-0.05, 0.05}};
  const StabilityResult s = assessStability(small, {}, {0, 0}, grid(0.2, 10), 0.0, 0.6);
  CHECK(s.centre_inside);
  CHECK(s.support_fraction == Approx(0.04));
  CHECK(s.reason ==
        "only 4% of the supported part's ground projection lies inside the support polygon (at "
        "least 60%)");
  // the footprint (e.g. a base) widens the second test
  const StabilityResult based =
      assessStability(small, grid(0.2, 2), {0, 0}, grid(0.2, 10), 0.0, 0.6);
  CHECK(based.support_fraction == Approx(0.36));
}

TEST_CASE("stability: a single connection must be at the centre") {
  const std::vector<Eigen::Vector2d> base = {{-0.3, -0.3}, {0.3, -0.3}, {0.3, 0.3}, {-0.3, 0.3}};
  CHECK(assessStability({{0.02, 0}}, base, {0, 0}, grid(0.2, 10), 0.05, 0.6).stable);
  const StabilityResult r = assessStability({{0.1, 0}}, base, {0, 0}, grid(0.2, 10), 0.05, 0.6);
  CHECK_FALSE(r.stable);
  CHECK(r.reason == "the single connection is 0.100 m from the supported centre (at most 0.050 m)");
}

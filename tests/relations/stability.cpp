// The two stability tests on hand-made polygons, and the geometry a support offers them.
#include "engine/relations/stability.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "tests/recognizers/scene_builder.h"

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

TEST_CASE("stability: a bent stick meets what it holds along its top, a straight one at its end") {
  test::SceneBuilder b;
  // a frame bent into a U: up 0.45 m, across 0.4 m, down again
  const int frame = b.polyline({{-0.2, 0, 0}, {-0.2, 0, 0.45}, {0.2, 0, 0.45}, {0.2, 0, 0}}, 0.02);
  const int leg = b.stick({0.5, 0, 0}, {0.5, 0, 0.45}, 0.02);
  const SupportGeometry bent = supportGeometry(b.scan, {frame});
  double lo = INFINITY, hi = -INFINITY;
  for (const Eigen::Vector2d& c : bent.connections)
    lo = std::min(lo, c.x()), hi = std::max(hi, c.x());
  // the crossbar's top band, the bar's diameter beyond each bend
  CHECK(lo == Approx(-0.21).margin(1e-6));
  CHECK(hi == Approx(0.21).margin(1e-6));
  CHECK(bent.tops.size() == bent.connections.size());
  const SupportGeometry straight = supportGeometry(b.scan, {leg});
  REQUIRE(straight.connections.size() == 1);
  CHECK(straight.connections[0].isApprox(Eigen::Vector2d(0.5, 0), 1e-9));
  CHECK(straight.footprint.size() == 2);
}

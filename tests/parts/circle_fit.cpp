// Circle fits (engine/parts/circle_fit.h) on arcs of known circles.
#include "engine/parts/circle_fit.h"

#include <catch2/catch.hpp>
#include <cmath>

using Catch::Detail::Approx;
using namespace fclass;

namespace {

/// Points of the circle of `radius` round (cx, cy, z) in a level plane, from angle `from`
/// to `to` (rad), every 0.01 rad.
std::vector<Eigen::Vector3d> arc(double cx, double cy, double z, double radius, double from,
                                 double to) {
  std::vector<Eigen::Vector3d> pts;
  for (double a = from; a <= to; a += 0.01)
    pts.emplace_back(cx + radius * std::cos(a), cy + radius * std::sin(a), z);
  return pts;
}

}  // namespace

TEST_CASE("fitCircleAlgebraic and fitCircleWithNormal find a level arc's circle") {
  const std::vector<Eigen::Vector3d> pts = arc(0.3, -0.2, 0.02, 0.12, -2.0, 2.5);
  for (const Circle3d& c : {fitCircleAlgebraic(pts, Eigen::Vector3d::UnitZ()),
                            fitCircleWithNormal(pts, Eigen::Vector3d::UnitZ())}) {
    REQUIRE(c.valid);
    CHECK(c.center.x() == Approx(0.3).margin(1e-6));
    CHECK(c.center.y() == Approx(-0.2).margin(1e-6));
    CHECK(c.center.z() == Approx(0.02).margin(1e-6));
    CHECK(c.radius == Approx(0.12).margin(1e-6));
    CHECK(c.rms == Approx(0).margin(1e-6));
  }
  // Too few points, or no normal: no circle.
  CHECK_FALSE(fitCircleAlgebraic({pts[0], pts[1]}, Eigen::Vector3d::UnitZ()).valid);
  CHECK_FALSE(fitCircleAlgebraic(pts, Eigen::Vector3d::Zero()).valid);
}

TEST_CASE("fitCircleAlgebraic keeps an oval rim's centre inside it") {
  // Two thirds of an oval 0.25 x 0.18 m round the origin: the near long side and both ends.
  std::vector<Eigen::Vector3d> pts;
  for (double a = -M_PI / 2 - 2.0; a <= -M_PI / 2 + 2.0; a += 0.01)
    pts.emplace_back(0.125 * std::cos(a), 0.09 * std::sin(a), 0);
  const Circle3d c = fitCircleAlgebraic(pts, Eigen::Vector3d::UnitZ());
  REQUIRE(c.valid);
  CHECK(std::abs(c.center.x()) < 0.01);
  CHECK(std::abs(c.center.y()) < 0.09);  // within the oval's half width
  CHECK(c.radius > 0.09);
  CHECK(c.radius < 0.2);
}

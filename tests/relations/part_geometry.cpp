// Convex hulls, polygons and part-set summaries.
#include "engine/relations/part_geometry.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "tests/recognizers/scene_builder.h"

using Catch::Detail::Approx;
using namespace fclass;

TEST_CASE("part_geometry: convex hull of a square with inner and collinear points") {
  const std::vector<Eigen::Vector2d> hull =
      convexHull({{0, 0}, {1, 0}, {0.5, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {0.2, 0.7}, {0, 0}});
  REQUIRE(hull.size() == 4);
  CHECK(polygonArea(hull) == Approx(1.0));
  CHECK(insideConvex(hull, {0.5, 0.5}));
  CHECK(insideConvex(hull, {1.0, 0.5}));  // on the boundary
  CHECK_FALSE(insideConvex(hull, {1.1, 0.5}));
  CHECK(insideConvex(hull, {1.05, 0.5}, 0.06));
  CHECK(signedDistanceConvex(hull, {0.5, 0.5}) == Approx(-0.5));
  CHECK(signedDistanceConvex(hull, {2.0, 0.5}) == Approx(1.0));
}

TEST_CASE("part_geometry: collinear points give a degenerate polygon that contains nothing") {
  const std::vector<Eigen::Vector2d> hull = convexHull({{0, 0}, {1, 0}, {2, 0}});
  CHECK(hull.size() == 2);
  CHECK(polygonArea(hull) == 0.0);
  CHECK_FALSE(insideConvex(hull, {1, 0}));
}

TEST_CASE("part_geometry: hulls of thousands of points, most of them inside") {
  SECTION("a grid: the four corners, counter-clockwise from the lowest-left") {
    std::vector<Eigen::Vector2d> grid;
    for (int i = 0; i <= 60; ++i)
      for (int j = 0; j <= 40; ++j) grid.emplace_back(0.3 + 0.005 * i, -0.1 + 0.005 * j);
    const std::vector<Eigen::Vector2d> hull = convexHull(grid);
    REQUIRE(hull.size() == 4);
    CHECK(hull[0] == grid.front());
    CHECK(hull[1] == grid[60 * 41]);
    CHECK(hull[2] == grid.back());
    CHECK(hull[3] == grid[40]);
  }
  SECTION("random blobs, discs and rings: the strict hull of every point") {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> unit(0, 1);
    for (int trial = 0; trial < 30; ++trial) {
      std::vector<Eigen::Vector2d> pts;
      const int n = 100 + 150 * trial;
      const Eigen::Vector2d centre(unit(rng) - 0.5, unit(rng) - 0.5);
      for (int k = 0; k < n; ++k) {
        const double a = 2 * M_PI * unit(rng);
        // Filled discs, thin rings and squashed blobs (a plate seen from above).
        const double r = trial % 3 == 0   ? std::sqrt(unit(rng))
                         : trial % 3 == 1 ? 1 - 0.01 * unit(rng)
                                          : unit(rng);
        pts.push_back(centre +
                      0.2 * r *
                          Eigen::Vector2d(std::cos(a), (trial % 3 == 2 ? 0.3 : 1) * std::sin(a)));
      }
      const std::vector<Eigen::Vector2d> hull = convexHull(pts);
      REQUIRE(hull.size() >= 3);
      const auto lowest =
          std::min_element(pts.begin(), pts.end(), [](const auto& a, const auto& b) {
            return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y();
          });
      CHECK(hull.front() == *lowest);
      const size_t h = hull.size();
      for (size_t i = 0; i < h; ++i) {
        const Eigen::Vector2d &a = hull[i], &b = hull[(i + 1) % h], &c = hull[(i + 2) % h];
        CHECK(std::find(pts.begin(), pts.end(), a) != pts.end());
        CHECK((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x() > 0);  // turns left
        double outside = 0;  // no point right of the edge a -> b
        for (const Eigen::Vector2d& q : pts)
          outside = std::max(outside, -((b - a).x() * (q - a).y() - (b - a).y() * (q - a).x()));
        CHECK(outside <= 1e-14);
      }
    }
  }
}

TEST_CASE("part_geometry: a set of side-by-side sticks has a surface normal") {
  test::SceneBuilder s;
  const int a = s.stick({0, 0, 0.4}, {0.5, 0, 0.4}, 0.04);
  const int b = s.stick({0, 0.1, 0.4}, {0.5, 0.1, 0.4}, 0.04);
  const PartSetShape shape = describeParts(s.scan, {a, b});
  CHECK(shape.sticks_only);
  CHECK(std::abs(shape.direction.x()) == Approx(1.0));
  CHECK(shape.normal.z() == Approx(1.0));
  CHECK(shape.centroid.z() == Approx(0.4));
  CHECK(shape.extents(0) == Approx(0.5).margin(0.01));
  CHECK(tiltFromUp(shape.normal) == Approx(0.0).margin(1e-6));
  CHECK(distanceToParts(s.scan, {0.25, 0.05, 0.4}, {a, b}) == Approx(0.03).margin(0.002));
  CHECK(partGap(s.scan, a, b) == Approx(0.06).margin(0.002));
}

TEST_CASE("part_geometry: ground projection of a tilted plate and of a stick") {
  test::SceneBuilder s;
  const int p = s.plate({0, 0, 0.5}, Eigen::Vector3d(1, 0, 1).normalized(), std::sqrt(2.0),
                        Eigen::Vector3d::UnitY(), 1.0);
  const std::vector<Eigen::Vector2d> proj = groundProjection(s.scan, {p}, 10);
  REQUIRE(proj.size() == 100);
  double xmin = 1e9, xmax = -1e9;
  for (const Eigen::Vector2d& q : proj) xmin = std::min(xmin, q.x()), xmax = std::max(xmax, q.x());
  CHECK(xmax - xmin == Approx(0.9));  // 1 m wide in x, sampled at cell centres
  const int st = s.stick({0, 0, 0}, {0, 0, 1}, 0.02);
  CHECK(upperEnd(s.part(st)).z() == Approx(1.0));
  CHECK(lowerEnd(s.part(st)).z() == Approx(0.0));
}

TEST_CASE("part_geometry: a square plate's rectangle follows its edges, not its principal axes") {
  test::SceneBuilder s;
  const double a = 30 * M_PI / 180;
  const Eigen::Vector3d u(std::cos(a), std::sin(a), 0), v(-std::sin(a), std::cos(a), 0);
  // a square seat 0.4 m turned 30 degrees: any pair of in-plane axes is principal
  const int seat = s.plate({0.1, 0.2, 0.45}, u, 0.4, v, 0.4);
  const PartSetShape sh = describeParts(s.scan, {seat});
  CHECK(sh.extents(0) == Approx(0.4).margin(0.011));
  CHECK(sh.extents(1) == Approx(0.4).margin(0.011));
  // axis 0 along one of the square's edges
  const double along = std::max(std::abs(sh.axes.col(0).dot(u)), std::abs(sh.axes.col(0).dot(v)));
  CHECK(along == Approx(1.0).margin(1e-3));
  CHECK(sh.box_center.isApprox(Eigen::Vector3d(0.1, 0.2, 0.45), 1e-3));
}

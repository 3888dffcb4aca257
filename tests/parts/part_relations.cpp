#include "engine/parts/part_relations.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

using Catch::Detail::Approx;
using namespace fclass;

TEST_CASE("two perpendicular sticks: angle, closest distance and contact") {
  std::vector<Eigen::Vector3d> pts;
  PrimitivePart a, b;
  a.id = 0;
  b.id = 1;
  for (int i = 0; i <= 100; ++i) {
    a.point_indices.push_back(static_cast<int>(pts.size()));
    pts.emplace_back(-0.25 + 0.005 * i, 0, 0.3);
  }
  for (int i = 0; i <= 100; ++i) {
    b.point_indices.push_back(static_cast<int>(pts.size()));
    pts.emplace_back(0, 0.03 + 0.004 * i, 0.3);
  }
  a.direction = Eigen::Vector3d::UnitX();
  b.direction = Eigen::Vector3d::UnitY();
  const PartRelation r = relateParts(b, a, pts, Connection::kOccluded, 12);
  CHECK(r.a == 0);
  CHECK(r.b == 1);
  CHECK(r.connection == Connection::kOccluded);
  CHECK(r.boundary_length == 12);
  CHECK(r.angle == Approx(M_PI / 2));
  CHECK(r.min_distance == Approx(0.03));
  CHECK((r.contact - Eigen::Vector3d(0, 0.015, 0.3)).norm() < 1e-9);
}

TEST_CASE("direction angles are undirected and within [0, pi/2]") {
  CHECK(directionAngle({0, 0, 1}, {0, 0, -1}) == Approx(0).margin(1e-9));
  CHECK(directionAngle({1, 0, 0}, {1, 1, 0}) == Approx(M_PI / 4));
  CHECK(directionAngle({1, 0, 0}, {-1, 1, 0}) == Approx(M_PI / 4));
}

TEST_CASE("closest pair of subsampled large sets is refined to the exact pair") {
  std::vector<Eigen::Vector3d> pts;
  std::vector<int> a, b;
  for (int i = 0; i < 3001; ++i) {
    a.push_back(static_cast<int>(pts.size()));
    pts.emplace_back(0.0001 * i, 0, 0);
  }
  for (int i = 0; i < 3001; ++i) {
    b.push_back(static_cast<int>(pts.size()));
    pts.emplace_back(0.12345, 0.05, 0.0001 * i);
  }
  const ClosestPair cp = closestPair(pts, a, b, 100);
  CHECK(cp.distance == Approx(std::hypot(0.00005, 0.05)).epsilon(1e-6));
}

TEST_CASE("closest pair on small sets is the first closest pair in list order, ties included") {
  // A 4x4 grid at z = 0 and a 3x3 one at z = 0.1 on the same 1 cm lattice: nine pairs
  // at exactly 0.1 m.
  std::vector<Eigen::Vector3d> pts;
  std::vector<int> a, b;
  for (int u = 0; u < 4; ++u)
    for (int v = 0; v < 4; ++v) {
      a.push_back(static_cast<int>(pts.size()));
      pts.emplace_back(0.01 * u, 0.01 * v, 0);
    }
  for (int u = 0; u < 3; ++u)
    for (int v = 0; v < 3; ++v) {
      b.push_back(static_cast<int>(pts.size()));
      pts.emplace_back(0.01 * u, 0.01 * v, 0.1);
    }
  const ClosestPair cp = closestPair(pts, a, b, 100);
  CHECK(cp.distance == Approx(0.1));
  // A double loop (a outer, b inner, strictly smaller wins) stops at a[0] and b[0].
  CHECK((cp.a - pts[a[0]]).norm() == 0);
  CHECK((cp.b - pts[b[0]]).norm() == 0);
  // One point of a equidistant from four points of b: the first of them in b's order.
  std::vector<Eigen::Vector3d> q = {
      {0.005, 0.005, 0}, {0, 0, 0.1}, {0.01, 0, 0.1}, {0, 0.01, 0.1}, {0.01, 0.01, 0.1}};
  std::vector<int> one = {0}, four = {1, 2, 3, 4};
  CHECK((closestPair(q, one, four, 100).b - q[1]).norm() == 0);
  std::reverse(four.begin(), four.end());
  CHECK((closestPair(q, one, four, 100).b - q[4]).norm() == 0);
  CHECK(closestPair(q, one, four, 100).distance == Approx(std::sqrt(0.01 + 2 * 0.005 * 0.005)));
}

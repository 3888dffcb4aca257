// supports_stably: legs under a seat, a leg off to one side, legs too short.
#include "engine/relations/supports_stably.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "tests/recognizers/scene_builder.h"

using Catch::Detail::Approx;
using namespace fclass;

TEST_CASE("supports_stably: four legs hold the seat, three in a line or short legs do not") {
  test::SceneBuilder s;
  const int seat =
      s.plate({0, 0, 0.45}, Eigen::Vector3d::UnitX(), 0.4, Eigen::Vector3d::UnitY(), 0.4);
  std::vector<int> legs;
  for (double x : {-0.19, 0.19})
    for (double y : {-0.19, 0.19}) legs.push_back(s.stick({x, y, 0}, {x, y, 0.44}, 0.03));
  std::vector<int> line;
  for (double x : {-0.15, 0.0, 0.15}) line.push_back(s.stick({x, 0.5, 0}, {x, 0.0, 0.44}, 0.03));
  const int shorty = s.stick({0, 0, 0}, {0, 0, 0.3}, 0.03);
  ParamSet params = ParamSet::defaults(supportsStablySpec().params);
  const RelationImpl impl = supportsStablyImpl();
  RelationResult r = impl.evaluate({s.scan, params, {legs, {seat}}});
  CHECK(r.holds);
  CHECK(r.value == Approx(1.0));
  CHECK(r.grade == Approx(1.0));
  r = impl.evaluate({s.scan, params, {{legs[0], legs[1]}, {seat}}});
  CHECK_FALSE(r.holds);
  CHECK(r.reason == "the connection points are collinear: their polygon has no area");
  r = impl.evaluate({s.scan, params, {{shorty}, {seat}}});
  CHECK_FALSE(r.holds);
  CHECK(r.reason == "the support's top is 0.150 m from the supported part (at most 0.050 m)");
  r = impl.evaluate({s.scan, params, {line, {seat}}});
  CHECK_FALSE(r.holds);
  CHECK(r.reason == "the connection points are collinear: their polygon has no area");
}

TEST_CASE("supports_stably: the support's own contacts (legs not seen) are its connections") {
  test::SceneBuilder s;
  const int seat =
      s.plate({0, 0, 0.45}, Eigen::Vector3d::UnitX(), 0.4, Eigen::Vector3d::UnitY(), 0.4);
  const int left = s.stick({-0.17, -0.17, 0}, {-0.17, -0.17, 0.44}, 0.03);
  const int right = s.stick({0.17, -0.17, 0}, {0.17, -0.17, 0.44}, 0.03);
  const ParamSet params = ParamSet::defaults(supportsStablySpec().params);
  const RelationImpl impl = supportsStablyImpl();
  // the two seen legs alone stand in a line
  RelationResult r = impl.evaluate({s.scan, params, {{left, right}, {seat}}});
  CHECK_FALSE(r.holds);
  CHECK(r.reason == "the connection points are collinear: their polygon has no area");
  // with the support's hypothesis's contacts, two of them hidden behind the seat
  RelationCall call{s.scan, params, {{left, right}, {seat}}};
  call.role_contacts = {
      {{-0.17, -0.17, 0.44}, {0.17, -0.17, 0.44}, {0.17, 0.17, 0.44}, {-0.17, 0.17, 0.44}}, {}};
  r = impl.evaluate(call);
  CHECK(r.holds);
  // 12 x 12 samples of the seat; the contacts' square (0.34 m) holds 10 x 10 of them
  CHECK(r.value == Approx(100.0 / 144));
}

TEST_CASE("supports_stably: a column's unseen base, published as its footprint, holds the seat") {
  test::SceneBuilder s;
  const int seat =
      s.plate({0, 0, 0.45}, Eigen::Vector3d::UnitX(), 0.4, Eigen::Vector3d::UnitY(), 0.4);
  const int column = s.stick({0, 0, 0.05}, {0, 0, 0.44}, 0.05);
  const ParamSet params = ParamSet::defaults(supportsStablySpec().params);
  const RelationImpl impl = supportsStablyImpl();
  RelationCall call{s.scan, params, {{column}, {seat}}};
  RelationResult r = impl.evaluate(call);
  CHECK_FALSE(r.holds);  // a bare pole's footprint is its own foot
  // the support's hypothesis: a disc of 0.25 m round the foot, removed with the floor
  std::vector<Eigen::Vector3d> disc;
  for (int k = 0; k < 12; ++k)
    disc.push_back({0.25 * std::cos(k * M_PI / 6), 0.25 * std::sin(k * M_PI / 6), 0});
  call.role_footprints = {disc, {}};
  r = impl.evaluate(call);
  CHECK(r.holds);
  // 12 x 12 samples of the seat; the four in its corners lie outside the 0.25 m dodecagon
  CHECK(r.value == Approx(140.0 / 144));
}

TEST_CASE("supports_stably: a dome seen from one side is held at its fitted axis") {
  test::SceneBuilder s;
  // the near half of a 0.5 m canopy: its points' centroid lies 0.2 m toward the sensor
  const int canopy =
      s.plate({0, -0.2, 0.9}, Eigen::Vector3d::UnitX(), 1.0, Eigen::Vector3d::UnitY(), 0.5);
  const int shaft = s.stick({0, 0, 0.1}, {0, 0, 0.9}, 0.02);
  ParamSet params = ParamSet::defaults(supportsStablySpec().params);
  test::setNumber(params, "min_support_fraction", 0.0);
  test::setNumber(params, "max_centre_offset", 0.1);
  const RelationImpl impl = supportsStablyImpl();
  RelationResult r = impl.evaluate({s.scan, params, {{shaft}, {canopy}}});
  CHECK_FALSE(r.holds);
  CHECK(r.reason == "the single connection is 0.200 m from the supported centre (at most 0.100 m)");
  // fitted by a sphere whose centre lies under the shaft, at the seen outline's edge
  QuadricFit& q = s.part(canopy).quadric;
  q.type = QuadricType::kSphere;
  q.center = Eigen::Vector3d(0, 0, 0.4);
  q.radius = 0.5;
  r = impl.evaluate({s.scan, params, {{shaft}, {canopy}}});
  CHECK(r.holds);
  // a fitted centre far beyond the outline is no evidence: the centroid again
  q.center = Eigen::Vector3d(0, 1.5, -2);
  r = impl.evaluate({s.scan, params, {{shaft}, {canopy}}});
  CHECK_FALSE(r.holds);
  // nor is an almost flat plate's huge sphere, whatever its centre: a radius of 8 m over
  // a 1 m plate would excuse a centre 2 m beyond it
  q.center = Eigen::Vector3d(0, 0, -7.1);
  q.radius = 8.0;
  r = impl.evaluate({s.scan, params, {{shaft}, {canopy}}});
  CHECK_FALSE(r.holds);
  CHECK(r.reason == "the single connection is 0.200 m from the supported centre (at most 0.100 m)");
}

TEST_CASE(
    "supports_stably: a dome the segmentation split is held at the axis fitted to all of it") {
  test::SceneBuilder s;
  // the near half of a dome's cap (sphere of radius 0.5 m about (0, 0, 0.4), above
  // z = 0.8), cut at x = 0 into two parts: their points' centroid lies 0.13 m toward the
  // sensor from the apex
  std::vector<Eigen::Vector3d> left, right;
  for (double x = -0.3; x <= 0.3; x += 0.01)
    for (double y = -0.3; y <= 0.0; y += 0.01) {
      const double r2 = x * x + y * y;
      if (r2 > 0.09) continue;
      const Eigen::Vector3d p(x, y, 0.4 + std::sqrt(0.25 - r2));
      (x < 0 ? left : right).push_back(p);
    }
  const int a = s.cloud(left, PartKind::kPlate, 0.07, true);
  const int b = s.cloud(right, PartKind::kPlate, 0.07, true);
  const int shaft = s.stick({0, 0, 0.1}, {0, 0, 0.9}, 0.02);
  ParamSet params = ParamSet::defaults(supportsStablySpec().params);
  test::setNumber(params, "min_support_fraction", 0.0);
  test::setNumber(params, "max_centre_offset", 0.1);
  const RelationImpl impl = supportsStablyImpl();
  CHECK(impl.evaluate({s.scan, params, {{shaft}, {a, b}}}).holds);
  // one half alone, without a fit of its own: its centroid, 0.17 m off
  const RelationResult half = impl.evaluate({s.scan, params, {{shaft}, {a}}});
  CHECK_FALSE(half.holds);
  CHECK(half.reason.rfind("the single connection is 0.1", 0) == 0);
}

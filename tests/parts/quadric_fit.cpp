#include "engine/parts/quadric_fit.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "tests/parts/synthetic_shapes.h"

using Catch::Detail::Approx;
using namespace fclass;
using namespace fclass::test;

TEST_CASE("a plane is fitted as a plane") {
  const auto pts = rectangle(0.3, 0.2, 0.005, oblique(), {0, 0, 0.2}, 0.0005);
  const QuadricFit q = fitBestQuadric(pts);
  CHECK(q.type == QuadricType::kPlane);
  CHECK(std::abs(q.axis.dot(oblique().col(2))) == Approx(1).margin(1e-4));
  CHECK(q.residual_rms == Approx(0.0005).epsilon(0.2));
}

TEST_CASE("a noisy cylinder patch gives its radius within 3%") {
  const auto pts = cylinderPatch(0.04, M_PI / 3, 0.1, 0.002, 0.0005);
  const QuadricFit c = fitCylinder(pts);
  REQUIRE(c.type == QuadricType::kCylinder);
  CHECK(c.radius == Approx(0.04).epsilon(0.03));
  CHECK(c.center.head<2>().norm() < 0.002);
  CHECK(fitBestQuadric(pts).type == QuadricType::kCylinder);
}

TEST_CASE("a sphere cap gives its radius") {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 40; ++j) {
      const double th = 0.8 * i / 40, ph = 2 * M_PI * j / 40;
      pts.push_back(Eigen::Vector3d(0.1, 0.2, 0.3) +
                    0.1 * Eigen::Vector3d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph),
                                          std::cos(th)));
    }
  const QuadricFit s = fitSphere(pts);
  REQUIRE(s.type == QuadricType::kSphere);
  CHECK(s.radius == Approx(0.1).epsilon(0.01));
  CHECK((s.center - Eigen::Vector3d(0.1, 0.2, 0.3)).norm() < 0.001);
  CHECK(fitBestQuadric(pts).type == QuadricType::kSphere);
}

TEST_CASE("a cone patch gives its half angle") {
  // Radius 4 cm at z = 0 growing with tan(20°), 15 cm tall.
  std::vector<Eigen::Vector3d> pts;
  const double t = std::tan(20 * M_PI / 180);
  for (int i = 0; i <= 60; ++i)
    for (int k = 0; k <= 75; ++k) {
      const double a = -1.2 + 2.4 * i / 60, z = -0.075 + 0.15 * k / 75;
      const double r = 0.04 + z * t;
      pts.emplace_back(r * std::cos(a), r * std::sin(a), z);
    }
  const QuadricFit c = fitCone(pts);
  REQUIRE(c.type == QuadricType::kCone);
  CHECK(std::abs(c.half_angle) == Approx(20 * M_PI / 180).epsilon(0.05));
  CHECK(c.residual_rms < 1e-4);
  CHECK(fitBestQuadric(pts).type == QuadricType::kCone);
}

TEST_CASE("an ellipsoid patch gives its semi-axes and orientation") {
  // Semi-axes 12, 7 and 4 cm along a rotated frame, centre off the origin; the half of
  // the surface facing +z of the frame (a depth camera sees one side), 1 mm noise-free.
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  const Eigen::Vector3d centre(0.05, -0.02, 0.4), semi(0.12, 0.07, 0.04);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j < 48; ++j) {
      const double th = 0.05 + 1.45 * i / 40, ph = 2 * M_PI * j / 48;
      const Eigen::Vector3d unit(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph),
                                 std::cos(th));
      pts.push_back(centre + R * unit.cwiseProduct(semi));
    }
  const QuadricFit e = fitEllipsoid(pts);
  REQUIRE(e.type == QuadricType::kEllipsoid);
  Eigen::Vector3d got = e.semi_axes;
  std::sort(got.data(), got.data() + 3);
  CHECK(got[0] == Approx(0.04).epsilon(0.02));
  CHECK(got[1] == Approx(0.07).epsilon(0.02));
  CHECK(got[2] == Approx(0.12).epsilon(0.02));
  CHECK((e.center - centre).norm() < 0.002);
  CHECK(std::abs(e.axis.dot(R.col(0))) == Approx(1).margin(1e-3));  // longest axis
  CHECK(e.residual_rms < 2e-4);
}

TEST_CASE("quadric distances are exact on the surfaces") {
  QuadricFit cyl;
  cyl.type = QuadricType::kCylinder;
  cyl.radius = 0.05;
  cyl.axis = Eigen::Vector3d::UnitZ();
  CHECK(quadricDistance(cyl, {0.08, 0, 3}) == Approx(0.03));
  QuadricFit e;
  e.type = QuadricType::kEllipsoid;
  e.semi_axes = {0.3, 0.2, 0.1};
  CHECK(quadricDistance(e, {0, 0.2, 0}) == Approx(0).margin(1e-12));
  CHECK(quadricDistance(e, {0, 0, 0.15}) == Approx(0.05));
  CHECK(quadricDof(QuadricType::kCone) == 6);
}

TEST_CASE("too few points give no quadric") {
  CHECK(fitBestQuadric({{0, 0, 0}, {1, 0, 0}}).type == QuadricType::kNone);
}

TEST_CASE("the best quadric is fitQuadrics' first, also where fits that cannot win are skipped") {
  // Residuals below every floor (only the plane is fitted), between the floors (some
  // models skipped) and above them all (every model fitted).
  const std::vector<std::vector<Eigen::Vector3d>> shapes = {
      rectangle(0.3, 0.2, 0.005, oblique(), {0, 0, 0.2}, 0.0005),
      rectangle(0.3, 0.2, 0.005, oblique(), {0, 0, 0.2}, 0.0045),
      rectangle(0.3, 0.2, 0.005, oblique(), {0, 0, 0.2}, 0.0070),
      cylinderPatch(0.04, M_PI / 3, 0.1, 0.002, 0.0005),
      cylinderPatch(0.04, M_PI / 2, 0.1, 0.002, 0.0030),
      cylinderPatch(0.03, M_PI, 0.2, 0.002, 0.0060)};
  int pruned = 0;
  for (const auto& pts : shapes) {
    const std::vector<QuadricFit> all = fitQuadrics(pts);
    REQUIRE_FALSE(all.empty());
    const QuadricFit best = fitBestQuadric(pts);
    CHECK(best.type == all.front().type);
    CHECK(best.score == all.front().score);
    CHECK(best.residual_rms == all.front().residual_rms);
    CHECK(best.radius == all.front().radius);
    pruned += all.front().score <= 0.002 * (1 + 0.15 * 6);  // the ellipsoid was skipped
  }
  CHECK(pruned >= 2);  // the skipping was exercised
}

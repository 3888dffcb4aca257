#include "engine/parts/containers.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "engine/parts/part_fitting.h"
#include "engine/parts/part_relations.h"
#include "tests/parts/mug_scene.h"

using Catch::Detail::Approx;
using namespace fclass;
using namespace fclass::test;

namespace {

// Object-frame points of the rendered scene and the indices of each label.
struct Rendered {
  Scan scan;
  Eigen::Isometry3d T;
  std::vector<Eigen::Vector3d> points;
  std::vector<std::vector<int>> by_label = std::vector<std::vector<int>>(5);
  Eigen::Vector3d sensor;
};

Rendered render(const MugScene& m) {
  Rendered r;
  std::vector<int> labels;
  r.scan = renderMug(m, &labels, &r.T);
  for (size_t i = 0; i < r.scan.points.size(); ++i) {
    if (labels[i] < 0) continue;
    r.by_label[labels[i]].push_back(static_cast<int>(r.points.size()));
    r.points.push_back(r.T * r.scan.points[i].cast<double>());
  }
  r.sensor = r.T.translation();
  return r;
}

PrimitivePart part(const Rendered& r, int label, int id) {
  PrimitivePart p = fitPart(r.points, r.by_label[label], r.sensor);
  p.id = id;
  return p;
}

/// A cup without a handle, its outer wall (part 0) and inside (part 1) fitted, and their
/// occlusion across the rim.
struct OpenCup {
  MugScene m;
  Rendered r;
  PrimitivePart outer, inner;
  std::vector<PartRelation> rel;
  OpenCup() {
    m.handle = false;
    r = render(m);
    outer = part(r, kOuter, 0);
    inner = part(r, kInner, 1);
    rel = {relateParts(outer, inner, r.points, Connection::kOccluded, 40)};
  }
  std::vector<Container> containers() const {
    return findContainers({outer, inner}, rel, r.points, nullptr);
  }
};

}  // namespace

TEST_CASE("a convex outer and a concave inner plate in occlusion form a container") {
  const OpenCup cup;
  const MugScene& m = cup.m;
  const Rendered& r = cup.r;
  const PrimitivePart &outer = cup.outer, &inner = cup.inner;
  REQUIRE(outer.deformed);
  REQUIRE(inner.deformed);
  CHECK(outer.convexity == 1);
  CHECK(inner.convexity == -1);
  CHECK(outer.quadric.type == QuadricType::kCylinder);
  const std::vector<Container> c = cup.containers();
  REQUIRE(c.size() == 1);
  CHECK(c[0].parts == std::vector<int>{0, 1});
  CHECK(c[0].aperture_found);
  CHECK(c[0].aperture_normal.z() == Approx(1).margin(0.02));
  CHECK(c[0].aperture_center.z() == Approx(m.height).margin(0.004));
  CHECK(c[0].aperture_center.head<2>().norm() < 0.004);
  CHECK(c[0].aperture_radius == Approx(0.038).margin(0.003));
  CHECK(c[0].outer_radius == Approx(m.r_outer).epsilon(0.03));
  CHECK(c[0].height == Approx(m.height).margin(0.004));
  // Without the occlusion relation there is no pair.
  const std::vector<PartRelation> connected = {
      relateParts(outer, inner, r.points, Connection::kDisconnected, 0)};
  const std::vector<Container> none = findContainers({outer, inner}, connected, r.points, nullptr);
  for (const Container& k : none) CHECK(k.parts.size() == 1);
}

TEST_CASE("an outer wall the elongation test calls a bent stick still holds the inside") {
  OpenCup cup;
  // the band of wall a high view leaves round the opening: long for its width
  cup.outer.kind = PartKind::kStick;
  const std::vector<Container> c = cup.containers();
  REQUIRE(c.size() == 1);
  CHECK(c[0].parts == std::vector<int>{0, 1});
  CHECK(c[0].aperture_found);
  // a straight stick (no curve round an axis) is no wall
  cup.outer.deformed = false;
  CHECK(cup.containers().empty());
}

TEST_CASE("a single upright cylinder is open when the sensor sees into it, closed with a lid") {
  MugScene m;
  m.handle = false;
  m.elevation = 0.7;
  {
    const Rendered r = render(m);
    const SpaceOracle oracle(r.scan, r.T);
    const std::vector<PrimitivePart> parts = {part(r, kOuter, 0)};
    const std::vector<Container> c = findContainers(parts, {}, r.points, &oracle);
    REQUIRE(c.size() == 1);
    CHECK(c[0].parts == std::vector<int>{0});
    CHECK(c[0].aperture_found);
    CHECK(c[0].aperture_radius == Approx(m.r_outer).epsilon(0.03));
    CHECK(c[0].aperture_center.z() == Approx(m.height).margin(0.004));
  }
  m.lid = true;
  {
    const Rendered r = render(m);
    const SpaceOracle oracle(r.scan, r.T);
    const std::vector<PrimitivePart> parts = {part(r, kOuter, 0)};
    const std::vector<Container> c = findContainers(parts, {}, r.points, &oracle);
    REQUIRE(c.size() == 1);
    CHECK_FALSE(c[0].aperture_found);
  }
}

TEST_CASE("flat plates make no container") {
  const std::vector<Eigen::Vector3d> pts = {{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}, {0.1, 0.1, 0}};
  PrimitivePart a;
  a.id = 0;
  a.point_indices = {0, 1, 2, 3};
  CHECK(findContainers({a}, {}, pts, nullptr).empty());
}

TEST_CASE("a shallow concave disc on top of a cylinder is a closed base, not an opening") {
  // An upturned cup: its base, recessed 6 mm inside the foot ring, is what the sensor
  // sees on top. The disc is concave and deformed like an inside, but it is neither a
  // wall (its points fill the disc to the centre) nor deep (6 mm of a 10 cm height).
  MugScene m;
  m.handle = false;
  Rendered r = render(m);
  const PrimitivePart outer = part(r, kOuter, 0);
  std::vector<int> disc;
  for (double x = -0.035; x <= 0.035; x += 0.002)
    for (double y = -0.035; y <= 0.035; y += 0.002) {
      const double rho2 = (x * x + y * y) / (0.035 * 0.035);
      if (rho2 > 1) continue;
      disc.push_back(static_cast<int>(r.points.size()));
      r.points.emplace_back(x, y, m.height - 0.006 * (1 - rho2));
    }
  PrimitivePart base = fitPart(r.points, disc, r.sensor);
  base.id = 1;
  REQUIRE(base.deformed);
  REQUIRE(base.convexity == -1);
  const std::vector<PartRelation> rel = {
      relateParts(outer, base, r.points, Connection::kConnected, 40)};
  for (const Container& c : findContainers({outer, base}, rel, r.points, nullptr))
    CHECK(c.parts.size() == 1);
}

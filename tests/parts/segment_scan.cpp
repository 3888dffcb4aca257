#include "engine/parts/segment_scan.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "engine/core/error.h"
#include "engine/io/scan_stride.h"
#include "tests/parts/mug_scene.h"

using Catch::Detail::Approx;
using namespace fclass;
using namespace fclass::test;

namespace {

MugScene kinectMug() {
  MugScene m;
  m.width = 640;
  m.height_px = 480;
  m.fx = m.fy = 525;
  return m;
}

/// Part with the most points whose truth label (majority) is `label`, or -1.
int partOfLabel(const SegmentedScan& s, const std::vector<int>& labels, int label) {
  int best = -1;
  size_t best_n = 0;
  for (const PrimitivePart& p : s.parts) {
    size_t n = 0;
    for (int i : p.point_indices) n += labels[s.scan_index[i]] == label ? 1 : 0;
    if (2 * n > p.point_indices.size() && n > best_n) {
      best = p.id;
      best_n = n;
    }
  }
  return best;
}

}  // namespace

TEST_CASE("a ray-cast mug: body one deformed plate in a container, handle its own part") {
  for (double azimuth : {0.0, 0.5}) {
    MugScene m = kinectMug();
    m.azimuth = azimuth;
    std::vector<int> labels;
    Eigen::Isometry3d T;
    const Scan scan = renderMug(m, &labels, &T);
    const SegmentedScan s = segmentScan(scan);
    REQUIRE(s.ground.found);
    CHECK(s.ground.normal_sensor.dot(T.linear().transpose() * Eigen::Vector3d::UnitZ()) ==
          Approx(1).margin(1e-3));
    const int outer = partOfLabel(s, labels, kOuter);
    const int inner = partOfLabel(s, labels, kInner);
    const int handle = partOfLabel(s, labels, kHandle);
    REQUIRE(outer >= 0);
    REQUIRE(inner >= 0);
    REQUIRE(handle >= 0);
    CHECK(handle != outer);
    const PrimitivePart& body = s.parts[outer];
    CHECK(body.kind == PartKind::kPlate);
    CHECK(body.deformed);
    CHECK(body.convexity == 1);
    REQUIRE(body.quadric.type == QuadricType::kCylinder);
    CHECK(body.quadric.radius == Approx(m.r_outer).epsilon(0.08));
    CHECK(std::abs(body.quadric.axis.z()) > 0.98);
    CHECK(body.max_z == Approx(m.height).margin(0.004));
    CHECK(s.parts[inner].convexity == -1);
    // The body's points are (almost) all of the outer wall.
    size_t outer_truth = 0;
    for (int l : labels) outer_truth += l == kOuter ? 1 : 0;
    CHECK(body.point_indices.size() > 0.85 * outer_truth);
    REQUIRE(s.containers.size() >= 1);
    const Container& c = s.containers[0];
    CHECK(c.parts == std::vector<int>{outer, inner});
    CHECK(c.aperture_found);
    CHECK(c.aperture_center.z() == Approx(m.height).margin(0.004));
    CHECK(c.aperture_radius == Approx(0.038).margin(0.004));
    CHECK(c.aperture_normal.z() > 0.98);
    // The handle is next to the body (its junctions may be hidden behind it).
    const PartRelation* r = s.relation(outer, handle);
    REQUIRE(r != nullptr);
    CHECK(r->min_distance < 0.03);
  }
}

TEST_CASE("options for a strided scan divide the point-count thresholds by the stride") {
  const SegmentOptions o;
  const SegmentOptions two = o.forStride(2), huge = o.forStride(1000);
  CHECK(two.lowlevel.min_cluster_points == (o.lowlevel.min_cluster_points + 1) / 2);
  CHECK(two.lowlevel.min_region_points == (o.lowlevel.min_region_points + 1) / 2);
  CHECK(two.merge.min_part_points == (o.merge.min_part_points + 1) / 2);
  CHECK(two.lowlevel.normal_min_window == o.lowlevel.normal_min_window);  // px stay px
  CHECK(two.merge.max_fit_points == o.merge.max_fit_points);
  CHECK(huge.lowlevel.min_cluster_points == 1);
  CHECK(o.forStride(1).lowlevel.min_cluster_points == o.lowlevel.min_cluster_points);
}

TEST_CASE("a ray-cast mug read at stride 2: the handle is still its own part") {
  std::vector<int> labels;
  const Scan full = renderMug(kinectMug(), &labels);
  Scan half = strideScan(full, 2);
  REQUIRE(half.stride == 2);
  std::vector<int> half_labels;
  for (int v = 0; v < full.height; v += 2)
    for (int u = 0; u < full.width; u += 2) half_labels.push_back(labels[v * full.width + u]);
  const SegmentedScan s = segmentScan(half);
  const int outer = partOfLabel(s, half_labels, kOuter);
  const int handle = partOfLabel(s, half_labels, kHandle);
  REQUIRE(outer >= 0);
  REQUIRE(handle >= 0);
  CHECK(handle != outer);
  REQUIRE(s.containers.size() >= 1);
  CHECK(s.containers[0].parts[0] == outer);
  // The same grid taken for a sensor's own (stride 1) keeps the full-resolution
  // thresholds, under which the handle is lost.
  half.stride = 1;
  const SegmentedScan as_sensor = segmentScan(half);
  CHECK(s.parts.size() == 3);
  CHECK(as_sensor.parts.size() == 2);
  CHECK(partOfLabel(as_sensor, half_labels, kHandle) == -1);
}

TEST_CASE("segmentation is deterministic") {
  const Scan scan = renderMug(kinectMug());
  const SegmentedScan a = segmentScan(scan), b = segmentScan(scan);
  REQUIRE(a.parts.size() == b.parts.size());
  for (size_t i = 0; i < a.parts.size(); ++i) {
    CHECK(a.parts[i].point_indices == b.parts[i].point_indices);
    CHECK(a.parts[i].extents == b.parts[i].extents);
    CHECK(a.parts[i].quadric.radius == b.parts[i].quadric.radius);
  }
  CHECK(a.point_part == b.point_part);
  REQUIRE(a.relations.size() == b.relations.size());
  for (size_t i = 0; i < a.relations.size(); ++i)
    CHECK(a.relations[i].min_distance == b.relations[i].min_distance);
}

TEST_CASE("bad options and empty scans are input errors") {
  SegmentOptions o;
  o.merge.rms_growth = 0;
  CHECK_THROWS_AS(segmentScan(renderMug(kinectMug()), o), InputError);
  std::string why;
  CHECK_FALSE(o.IsValid(&why));
  CHECK(why.find("rms_growth") != std::string::npos);
  Scan empty;
  empty.width = 4;
  empty.height = 2;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  empty.points.assign(8, Eigen::Vector3f(nan, nan, nan));
  CHECK_THROWS_AS(segmentScan(empty), InputError);
}

TEST_CASE("up vector values (--up) parse or name the bad value") {
  CHECK_FALSE(parseUpVector("ground").has_value());
  CHECK(parseUpVector("0,-1,0")->isApprox(Eigen::Vector3d(0, -1, 0)));
  CHECK_THROWS_WITH(parseUpVector("0,0,0"), Catch::Contains("'0,0,0'"));
  CHECK_THROWS_AS(parseUpVector("up"), InputError);
  CHECK_THROWS_AS(parseUpVector("1,2,3,4"), InputError);
}

#include "engine/lowlevel/cluster_refinement.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <map>

#include "engine/lowlevel/low_level.h"
#include "tests/lowlevel/synthetic_scene.h"

using fclass::LowLevelOptions;
using fclass::LowLevelResult;
using fclass::test::SyntheticScene;

namespace {

/// For each box / cylinder hit id of the scene (1, 2, ...): how many of its pixels each
/// cluster holds (pixels in no cluster, at the floor, are left out).
std::map<int, std::map<int, int>> clustersOfHits(const SyntheticScene& s, const LowLevelResult& r) {
  std::map<int, std::map<int, int>> out;
  for (std::size_t i = 0; i < s.hit.size(); ++i)
    if (s.hit[i] > 0 && r.cluster_of[i] >= 0) ++out[s.hit[i]][r.cluster_of[i]];
  return out;
}

/// The cluster holding most of a hit id's clustered pixels, and the fraction it holds.
std::pair<int, double> mainCluster(const std::map<int, int>& of) {
  int best = -1, best_n = -1, total = 0;
  for (const auto& [c, n] : of) {
    total += n;
    if (n > best_n) best = c, best_n = n;
  }
  return {best, total > 0 ? static_cast<double>(best_n) / total : 0};
}

/// A 0.3 m wide, 0.2 m deep, 0.15 m high box flush in front of a 0.4 m high one, seen
/// from the front and above: one Euclidean cluster, two objects.
SyntheticScene lowBoxFlushAgainstTallBox() {
  SyntheticScene s;
  s.boxes.push_back({{-0.15, -0.2, 0.0}, {0.15, 0.0, 0.15}});  // low, in front
  s.boxes.push_back({{-0.15, 0.0, 0.0}, {0.15, 0.2, 0.40}});   // tall, behind
  s.eye = {0.0, -1.1, 0.9};
  s.target = {0.0, 0.0, 0.15};
  s.noise_k = 1.5e-3;
  return s;
}

}  // namespace

TEST_CASE("two solids flush against each other are parted at their concave seam",
          "[lowlevel][refinement]") {
  SyntheticScene s = lowBoxFlushAgainstTallBox();
  const fclass::Scan scan = s.render();
  LowLevelOptions off;
  off.seam_cutting = false;
  const LowLevelResult joined = fclass::runLowLevel(scan, off);
  REQUIRE(joined.clusters.size() == 1);  // one Euclidean cluster without seam cutting
  CHECK(joined.refinement.splits == 0);

  const LowLevelResult r = fclass::runLowLevel(scan, LowLevelOptions{});
  CHECK(r.refinement.seams >= 1);
  CHECK(r.refinement.splits == 1);
  REQUIRE(r.clusters.size() == 2);
  const auto of = clustersOfHits(s, r);
  const auto [low, low_share] = mainCluster(of.at(1));
  const auto [tall, tall_share] = mainCluster(of.at(2));
  CHECK(low != tall);
  CHECK(low_share > 0.99);
  CHECK(tall_share > 0.99);
  // Clusters are rebuilt: largest first, heights from the plane, object = cluster 0.
  CHECK(r.clusters[0].point_indices.size() >= r.clusters[1].point_indices.size());
  CHECK(r.clusters[static_cast<std::size_t>(tall)].max_height == Approx(0.40).margin(0.01));
  // A few pixels of the tall box along the seam go with the low one.
  CHECK(r.clusters[static_cast<std::size_t>(low)].max_height == Approx(0.15).margin(0.02));
  CHECK(r.object_indices == r.clusters[0].point_indices);
  for (const auto& region : r.regions)
    for (int i : region.point_indices) REQUIRE(r.cluster_of[i] == region.cluster);
}

TEST_CASE("a box standing on a box stays one object", "[lowlevel][refinement]") {
  // The top box's lowest point is far above its own lower half: no object of its own.
  SyntheticScene s;
  s.boxes.push_back({{-0.2, -0.2, 0.0}, {0.2, 0.2, 0.2}});
  s.boxes.push_back({{-0.08, -0.08, 0.2}, {0.08, 0.08, 0.3}});
  s.eye = {0.0, -1.1, 0.9};
  s.target = {0.0, 0.0, 0.15};
  s.noise_k = 1.5e-3;
  const fclass::Scan scan = s.render();
  const LowLevelResult r = fclass::runLowLevel(scan, LowLevelOptions{});
  CHECK(r.refinement.seams >= 1);
  CHECK(r.refinement.splits == 0);
  REQUIRE(r.clusters.size() == 1);
  const auto of = clustersOfHits(s, r);
  CHECK(mainCluster(of.at(1)).first == 0);
  CHECK(mainCluster(of.at(2)).first == 0);
}

TEST_CASE("a thin back against a solid seat stays with it", "[lowlevel][refinement]") {
  // A 2 cm plate rising behind a block: a concave fold, but the plate is no solid.
  SyntheticScene s;
  s.boxes.push_back({{-0.2, -0.2, 0.0}, {0.2, 0.2, 0.4}});
  s.boxes.push_back({{-0.2, 0.2, 0.0}, {0.2, 0.22, 0.8}});
  s.eye = {0.0, -1.4, 1.2};
  s.target = {0.0, 0.0, 0.3};
  s.noise_k = 1.5e-3;
  const fclass::Scan scan = s.render();
  const LowLevelResult r = fclass::runLowLevel(scan, LowLevelOptions{});
  CHECK(r.refinement.seams >= 1);
  CHECK(r.refinement.splits == 0);
  REQUIRE(r.clusters.size() == 1);
}

TEST_CASE("a surface cut in two by a post in front is joined again", "[lowlevel][refinement]") {
  // A long low box behind a thin post that hides a band of it from top to bottom.
  SyntheticScene s;
  s.boxes.push_back({{-0.35, 0.1, 0.0}, {0.35, 0.25, 0.2}});     // the object
  s.boxes.push_back({{-0.03, -0.35, 0.0}, {0.03, -0.29, 0.9}});  // the post, in front
  s.eye = {0.0, -1.2, 0.6};
  s.target = {0.0, 0.1, 0.1};
  s.noise_k = 1.5e-3;
  const fclass::Scan scan = s.render();
  LowLevelOptions off;
  off.bridge_min_lines = 0;
  const LowLevelResult apart = fclass::runLowLevel(scan, off);
  const auto of_apart = clustersOfHits(s, apart);
  // Without bridging the box's two halves are two clusters of similar size.
  REQUIRE(of_apart.at(1).size() == 2);
  const int left = of_apart.at(1).begin()->second, right = of_apart.at(1).rbegin()->second;
  CHECK(std::min(left, right) > 0.8 * std::max(left, right));
  CHECK(apart.refinement.bridges == 0);

  const LowLevelResult r = fclass::runLowLevel(scan, LowLevelOptions{});
  CHECK(r.refinement.bridges == 1);
  CHECK(r.clusters.size() == apart.clusters.size() - 1);
  const auto of = clustersOfHits(s, r);
  REQUIRE(of.at(1).size() == 1);
  CHECK(of.at(1).begin()->first == 0);      // the whole box is the object
  CHECK(mainCluster(of.at(2)).first != 0);  // the post stays clutter
  CHECK(r.object_indices.size() == static_cast<std::size_t>(of.at(1).begin()->second));
}

TEST_CASE("two objects with floor between them are not bridged", "[lowlevel][refinement]") {
  // Same heights and faces in one plane, but the gap shows the floor behind them.
  SyntheticScene s;
  s.boxes.push_back({{-0.35, 0.1, 0.0}, {-0.05, 0.25, 0.2}});
  s.boxes.push_back({{0.05, 0.1, 0.0}, {0.35, 0.25, 0.2}});
  s.eye = {0.0, -1.2, 0.6};
  s.target = {0.0, 0.1, 0.1};
  s.noise_k = 1.5e-3;
  const fclass::Scan scan = s.render();
  const LowLevelResult r = fclass::runLowLevel(scan, LowLevelOptions{});
  CHECK(r.refinement.bridges == 0);
  REQUIRE(r.clusters.size() == 2);
  const auto of = clustersOfHits(s, r);
  CHECK(mainCluster(of.at(1)).first != mainCluster(of.at(2)).first);
}

TEST_CASE("refinement options are validated with field, value and bound",
          "[lowlevel][refinement]") {
  std::string why;
  LowLevelOptions o;
  o.seam_min_fold_deg = 180;
  CHECK_FALSE(o.IsValid(&why));
  CHECK(why == "seam_min_fold_deg: 180 must be in (0, 180)");
  o = LowLevelOptions{};
  o.seam_min_outline_fill = 1.5;
  CHECK_FALSE(o.IsValid(&why));
  CHECK(why == "seam_min_outline_fill: 1.5 must be in [0, 1]");
  o = LowLevelOptions{};
  o.bridge_tangent_px = 0;
  CHECK_FALSE(o.IsValid(&why));
  CHECK(why == "bridge_tangent_px: 0 must be in [1, 50] px");
  o = LowLevelOptions{};
  o.bridge_max_gap = -0.1;
  CHECK_FALSE(o.IsValid(&why));
  CHECK(why == "bridge_max_gap: -0.1 must be > 0 m");
}

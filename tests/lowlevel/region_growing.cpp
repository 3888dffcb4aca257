#include "engine/lowlevel/region_growing.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <map>

#include "engine/lowlevel/low_level.h"
#include "tests/lowlevel/scenes.h"

using fclass::LowLevelOptions;
using fclass::Region;
using fclass::RegionConnection;

namespace {

/// The object's regions with ≥ min_points points, largest first.
std::vector<const Region*> bigRegions(const fclass::LowLevelResult& r, std::size_t min_points) {
  std::vector<const Region*> out;
  for (const Region& g : r.regions)
    if (g.cluster == 0 && g.point_indices.size() >= min_points) out.push_back(&g);
  std::sort(out.begin(), out.end(), [](const Region* a, const Region* b) {
    return a->point_indices.size() > b->point_indices.size();
  });
  return out;
}

double degrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180 / M_PI;
}

}  // namespace

TEST_CASE("two faces meeting at 90 degrees: a crease, two regions, connected", "[lowlevel]") {
  auto scene = fclass::test::boxOnFloor();
  const fclass::Scan scan = scene.render();
  const auto r = fclass::runLowLevel(scan, LowLevelOptions{});
  const auto big = bigRegions(r, 1000);
  REQUIRE(big.size() == 2);  // front face and top; the sides are edge-on
  const Eigen::Matrix3d rt = scene.rotation().transpose();
  const Eigen::Vector3d front = rt * -Eigen::Vector3d::UnitY(), top = rt * Eigen::Vector3d::UnitZ();
  const Region* f =
      degrees(big[0]->mean_normal, front) < degrees(big[1]->mean_normal, front) ? big[0] : big[1];
  const Region* t = f == big[0] ? big[1] : big[0];
  CHECK(degrees(f->mean_normal, front) < 3.0);
  CHECK(degrees(t->mean_normal, top) < 3.0);
  // Each face is one region: nearly all of its points.
  const Eigen::Matrix3d rot = scene.rotation();
  int front_pixels = 0, front_in_f = 0;
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    if (scene.hit[i] != 1) continue;
    const Eigen::Vector3d pw = rot * scan.points[i].cast<double>() + scene.eye;
    if (pw.y() > -0.049 || pw.z() < 0.03) continue;
    ++front_pixels;
    front_in_f += r.region_of[i] == f->id;
  }
  CHECK(front_in_f > 0.95 * front_pixels);
  // Crease points lie along the shared edge (world z ≈ 0.2, y ≈ -0.05).
  int crease = 0, crease_off_edge = 0;
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    if (!(r.edge_flags[i] & fclass::kCreaseEdge) || r.cluster_of[i] != 0) continue;
    const Eigen::Vector3d pw = rot * scan.points[i].cast<double>() + scene.eye;
    ++crease;
    const bool near_edge = std::abs(pw.z() - 0.2) < 0.03 && std::abs(pw.y() + 0.05) < 0.03;
    const bool near_side = std::abs(std::abs(pw.x()) - 0.1) < 0.03;
    crease_off_edge += !(near_edge || near_side);
  }
  CHECK(crease > 100);
  CHECK(crease_off_edge < 0.05 * crease);
  // The two faces are adjacent and connected.
  const int a = std::min(f->id, t->id), b = std::max(f->id, t->id);
  const auto it =
      std::find_if(r.graph.begin(), r.graph.end(),
                   [&](const fclass::RegionAdjacency& e) { return e.a == a && e.b == b; });
  REQUIRE(it != r.graph.end());
  CHECK(it->connection == RegionConnection::kConnected);
  CHECK(it->occluder == -1);
  CHECK(it->boundary_length > 150);  // the 0.2 m edge spans ~120 px on each side
  CHECK(it->continuous_links > 0.9 * (it->continuous_links + it->jump_links));
}

TEST_CASE("regions carry their statistics and cover the clusters", "[lowlevel]") {
  auto scene = fclass::test::boxOnFloor();
  const fclass::Scan scan = scene.render();
  const auto r = fclass::runLowLevel(scan, LowLevelOptions{});
  std::size_t covered = 0;
  for (std::size_t k = 0; k < r.regions.size(); ++k) {
    const Region& g = r.regions[k];
    CHECK(g.id == static_cast<int>(k));
    CHECK(g.point_indices.size() >= 30);
    CHECK(std::is_sorted(g.point_indices.begin(), g.point_indices.end()));
    CHECK(g.mean_normal.norm() == Approx(1.0));
    for (int i : g.point_indices) REQUIRE(r.region_of[i] == g.id);
    covered += g.point_indices.size();
    if (k > 0) CHECK(r.regions[k - 1].point_indices.front() < g.point_indices.front());
  }
  CHECK(covered >= 0.98 * r.object_indices.size());
}

TEST_CASE("a cylinder is one smooth region", "[lowlevel]") {
  fclass::test::SyntheticScene s;
  s.cylinders.push_back({{0, 0}, 0.05, 0, 0.25});
  s.eye = {0, -0.9, 0.35};
  s.target = {0, 0, 0.12};
  s.noise_k = 1.5e-3;
  const fclass::Scan scan = s.render();
  const auto r = fclass::runLowLevel(scan, LowLevelOptions{});
  const auto big = bigRegions(r, 500);
  REQUIRE(big.size() >= 1);
  int side = 0;
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    const Eigen::Vector3d pw = s.rotation() * scan.points[i].cast<double>() + s.eye;
    if (s.hit[i] == 1 && pw.z() > 0.03 && pw.z() < 0.24) ++side;
  }
  CHECK(big[0]->point_indices.size() > 0.85 * side);
}

namespace {

/// A 0.45 × 0.42 × 0.035 m plate at 0.45 m on four 3 × 3 cm legs inset 3 cm, with a
/// 0.4 m tall, 2.5 cm thick plate standing on its back edge; seen from 1.7 m at ~30° down
/// and 30° from the front, Kinect-like noise. Boxes: 0 seat, 1–4 legs, 5 back.
fclass::test::SyntheticScene seatOnFourLegs() {
  fclass::test::SyntheticScene s;
  const double hx = 0.225, hy = 0.21, z0 = 0.45, t = 0.035, leg = 0.03, inset = 0.03;
  s.boxes.push_back({{-hx, -hy, z0 - t}, {hx, hy, z0}});
  for (int k = 0; k < 4; ++k) {
    const double x = k % 2 ? hx - inset - leg : -hx + inset;
    const double y = k / 2 ? hy - inset - leg : -hy + inset;
    s.boxes.push_back({{x, y, 0.0}, {x + leg, y + leg, z0 - t}});
  }
  s.boxes.push_back({{-hx, hy - 0.025, z0}, {hx, hy, z0 + 0.4}});
  s.eye = {-0.75, -1.3, 1.3};
  s.target = {0.0, 0.0, 0.35};
  s.noise_k = 1.5e-3;
  s.dropout = 0.005;
  return s;
}

}  // namespace

TEST_CASE("a seat on four legs with a back: seat top, back and each leg apart", "[lowlevel]") {
  auto scene = seatOnFourLegs();
  const fclass::Scan scan = scene.render();
  const auto r = fclass::runLowLevel(scan, LowLevelOptions{});
  const Eigen::Matrix3d rot = scene.rotation();
  // Truth part of each point: 0 seat top, 1–4 legs (below the seat by 3 cm or more, so
  // the band a region may legitimately spill into is not counted), 5 back front face.
  std::vector<int> part(scan.points.size(), -1);
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    if (scene.hit[i] <= 0 || r.region_of[i] < 0) continue;
    const Eigen::Vector3d pw = rot * scan.points[i].cast<double>() + scene.eye;
    const int box = scene.hit[i] - 1;
    if (box == 0 && pw.z() > 0.445 && pw.y() < 0.15) part[i] = 0;
    if (box >= 1 && box <= 4 && pw.z() < 0.38) part[i] = box;
    if (box == 5 && pw.y() < 0.19 && pw.z() > 0.5) part[i] = 5;
  }
  // The region holding most of each part, and its share of the part.
  std::map<int, std::map<int, int>> count;  // part -> region -> points
  std::map<int, int> total;
  for (std::size_t i = 0; i < part.size(); ++i)
    if (part[i] >= 0) ++count[part[i]][r.region_of[i]], ++total[part[i]];
  auto majority = [&](int p) {
    int best = -1, n = 0;
    for (const auto& [region, c] : count[p])
      if (c > n) best = region, n = c;
    return best;
  };
  REQUIRE(total[0] > 2000);
  REQUIRE(total[5] > 2000);
  const int seat = majority(0), back = majority(5);
  CHECK(seat != back);
  CHECK(count[0][seat] > 0.9 * total[0]);
  CHECK(count[5][back] > 0.9 * total[5]);
  int legs_seen = 0;
  for (int leg = 1; leg <= 4; ++leg) {
    if (total[leg] < 150) continue;  // hidden behind another leg
    ++legs_seen;
    const int g = majority(leg);
    INFO("leg " << leg << ": " << total[leg] << " points, " << count[leg][g] << " in region " << g);
    CHECK(g != seat);
    CHECK(g != back);
    // A box leg shows two faces at 90°, so it may be two regions, but neither is the
    // seat's or the back's.
    CHECK(count[leg][seat] + count[leg][back] < 0.1 * total[leg]);
  }
  CHECK(legs_seen >= 3);
}

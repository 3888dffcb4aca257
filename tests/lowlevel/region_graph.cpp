#include "engine/lowlevel/region_graph.h"

#include <catch2/catch.hpp>
#include <map>

#include "engine/lowlevel/low_level.h"
#include "tests/lowlevel/scenes.h"

using fclass::LowLevelOptions;
using fclass::RegionConnection;

namespace {

/// The region holding most pixels that hit `what`.
int dominantRegion(const fclass::LowLevelResult& r, const std::vector<int>& hit, int what) {
  std::map<int, int> votes;
  for (std::size_t i = 0; i < hit.size(); ++i)
    if (hit[i] == what && r.region_of[i] >= 0) ++votes[r.region_of[i]];
  int best = -1, count = 0;
  for (const auto& [id, n] : votes)
    if (n > count) best = id, count = n;
  return best;
}

}  // namespace

TEST_CASE("a plate in front of another occludes it", "[lowlevel]") {
  auto scene = fclass::test::plateInFrontOfPlate();
  const fclass::Scan scan = scene.render();
  const auto r = fclass::runLowLevel(scan, LowLevelOptions{});
  REQUIRE(r.clusters.size() == 2);
  const int near = dominantRegion(r, scene.hit, 1), far = dominantRegion(r, scene.hit, 2);
  REQUIRE(near >= 0);
  REQUIRE(far >= 0);
  REQUIRE(near != far);
  const auto it =
      std::find_if(r.graph.begin(), r.graph.end(), [&](const fclass::RegionAdjacency& e) {
        return e.a == std::min(near, far) && e.b == std::max(near, far);
      });
  REQUIRE(it != r.graph.end());
  CHECK(it->connection == RegionConnection::kOccluded);
  CHECK(it->occluder == near);
  CHECK(it->jump_links > 100);
  // The near plate is 0.35 m in front: the mean jump has that size and the sign of
  // the occluder.
  const double jump = it->occluder == it->a ? it->mean_jump : -it->mean_jump;
  CHECK(jump > 0.3);
  CHECK(jump < 0.6);
  // The graph is sorted and each pair appears once.
  for (std::size_t k = 1; k < r.graph.size(); ++k)
    CHECK(std::make_pair(r.graph[k - 1].a, r.graph[k - 1].b) <
          std::make_pair(r.graph[k].a, r.graph[k].b));
}

TEST_CASE("the region graph classifies links by their depth", "[lowlevel]") {
  // A hand-made 6×1 grid: regions 0 | 1 continuous, 1 | 2 a jump with 2 in front.
  fclass::Scan s;
  s.width = 6;
  s.height = 2;
  for (int v = 0; v < 2; ++v)
    for (int u = 0; u < 6; ++u) s.points.emplace_back(0.001f * u, 0.001f * v, u < 4 ? 1.0f : 0.6f);
  const std::vector<int> region_of = {0, 0, 1, 1, 2, 2, 0, 0, 1, 1, 2, 2};
  const auto ranges = fclass::pointRanges(s);
  const auto nb = fclass::Neighbourhood::grid(s);
  LowLevelOptions opt;
  opt.graph_window = 1;
  opt.min_boundary_links = 1;
  const auto g = fclass::buildRegionGraph(s, ranges, region_of, nb, opt);
  REQUIRE(g.size() == 2);
  CHECK(g[0].a == 0);
  CHECK(g[0].b == 1);
  CHECK(g[0].connection == RegionConnection::kConnected);
  CHECK(g[0].continuous_links + g[0].jump_links == 4);  // 2 horizontal + 2 diagonal
  CHECK(g[1].a == 1);
  CHECK(g[1].b == 2);
  CHECK(g[1].connection == RegionConnection::kOccluded);
  CHECK(g[1].occluder == 2);
  CHECK(g[1].a_nearer_links == 0);
  CHECK(g[1].mean_jump == Approx(-0.4).margin(0.01));
  CHECK(g[1].boundary_length == 4);
}

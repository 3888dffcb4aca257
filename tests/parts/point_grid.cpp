#include "engine/parts/point_grid.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <random>

namespace {

/// Brute-force answer to pointsWithin, ascending.
std::vector<int> within(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& p,
                        double r) {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(pts.size()); ++i)
    if ((pts[i] - p).squaredNorm() <= r * r) out.push_back(i);
  return out;
}

/// Checks a grid's voxel lookups and radius queries against brute force.
void checkAgainstBruteForce(const std::vector<Eigen::Vector3d>& pts, double cell) {
  const fclass::PointGrid grid(pts, {}, cell);
  int total = 0;
  for (int v = 0; v < grid.voxelCount(); ++v) {
    CHECK(grid.find(grid.voxelKey(v)) == v);
    total += static_cast<int>(grid.voxelPoints(v).size());
  }
  CHECK(total == static_cast<int>(pts.size()));
  const fclass::PointGrid::Key outside = {grid.voxelKey(0)[0] + 100000, 0, 0};
  CHECK(grid.find(outside) == -1);
  // Each voxel's neighbours: exactly the other voxels whose keys differ by at most one
  // along every axis, each once.
  for (int v = 0; v < grid.voxelCount(); v += 7) {
    std::vector<int> seen, expected;
    grid.forEachNeighbourVoxel(v, [&](int w) { seen.push_back(w); });
    for (int w = 0; w < grid.voxelCount(); ++w) {
      bool near = w != v;
      for (int a = 0; a < 3; ++a)
        near = near && std::abs(grid.voxelKey(w)[a] - grid.voxelKey(v)[a]) <= 1;
      if (near) expected.push_back(w);
    }
    std::sort(seen.begin(), seen.end());
    REQUIRE(seen == expected);
  }
  for (size_t k = 0; k < pts.size(); k += 37)
    for (double r : {0.5 * cell, 1.8 * cell, 3.0 * cell}) {
      const std::vector<int> expected = within(pts, pts[k], r);
      REQUIRE(grid.pointsWithin(pts[k], r) == expected);
      // Counting with a further test (here: above the query point) counts the same points.
      const int above = static_cast<int>(std::count_if(
          expected.begin(), expected.end(), [&](int i) { return pts[i].z() > pts[k].z(); }));
      REQUIRE(grid.countPointsWithin(pts[k], r, [](const Eigen::Vector3d& d) {
        return static_cast<int>(d.z() > 0);
      }) == above);
    }
}

}  // namespace

TEST_CASE(
    "PointGrid: lookups, neighbour voxels and radius queries match brute force, compact or spread "
    "out") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  // A compact patch (its voxels' bounding box is small: a dense index)...
  std::vector<Eigen::Vector3d> patch;
  for (int i = 0; i < 2000; ++i) patch.emplace_back(u(rng), u(rng), 0.01 * u(rng));
  checkAgainstBruteForce(patch, 0.005);
  // ... and two clumps 200 km apart (a bounding box far too large: hashed lookups).
  std::vector<Eigen::Vector3d> apart;
  for (int i = 0; i < 500; ++i) apart.emplace_back(u(rng), u(rng), u(rng));
  for (int i = 0; i < 500; ++i) apart.emplace_back(2e5 + u(rng), u(rng), u(rng));
  checkAgainstBruteForce(apart, 0.01);
}

#include "engine/lowlevel/pixel_hull.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <random>

using fclass::Pixel;

namespace {

/// All four corners of every pixel of idx.
std::vector<Pixel> corners(int width, const std::vector<int>& idx) {
  std::vector<Pixel> out;
  for (int i : idx) {
    const long u = i % width, v = i / width;
    for (int c = 0; c < 4; ++c) out.push_back({u + (c & 1), v + (c >> 1)});
  }
  return out;
}

}  // namespace

TEST_CASE("pixelHull of one pixel, an L and a diagonal staircase", "[lowlevel]") {
  const int width = 10;
  CHECK(fclass::pixelHull(width, {}).empty());
  // Pixel (3, 2): its square, counter-clockwise from (3, 2).
  const std::vector<Pixel> one = fclass::pixelHull(width, {2 * width + 3});
  CHECK(one == std::vector<Pixel>{{3, 2}, {4, 2}, {4, 3}, {3, 3}});
  CHECK(fclass::hullArea(one) == 1.0);
  // An L: column u = 1 for v = 1..3 and row v = 3 for u = 1..4 (6 px²). Its hull cuts
  // across the inner corner, adding the triangle (2,1) (5,3) (2,3) of 3 px².
  std::vector<int> l = {1 * width + 1, 2 * width + 1};
  for (int u = 1; u <= 4; ++u) l.push_back(3 * width + u);
  const std::vector<Pixel> hull = fclass::pixelHull(width, l);
  CHECK(hull == std::vector<Pixel>{{1, 1}, {2, 1}, {5, 3}, {5, 4}, {1, 4}});
  CHECK(fclass::hullArea(hull) == 9.0);
  // A staircase (u, u) for u = 0..4: the collinear corners along both diagonals drop out.
  std::vector<int> stairs;
  for (int u = 0; u < 5; ++u) stairs.push_back(u * width + u);
  CHECK(fclass::pixelHull(width, stairs) ==
        std::vector<Pixel>{{0, 0}, {1, 0}, {5, 4}, {5, 5}, {4, 5}, {0, 1}});
}

TEST_CASE("pixelHull is the strict convex hull of every pixel corner", "[lowlevel]") {
  const int width = 40;
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    // Random blobs: pixels around a few centres, sometimes far apart (hull with gaps).
    std::vector<int> idx;
    const int n = 1 + static_cast<int>(rng() % 60);
    const int cu = static_cast<int>(rng() % 30), cv = static_cast<int>(rng() % 30);
    for (int k = 0; k < n; ++k) {
      const int u = std::min(width - 1, cu + static_cast<int>(rng() % (1 + trial % 11)));
      const int v = cv + static_cast<int>(rng() % (1 + trial % 7));
      idx.push_back(v * width + u);
    }
    const std::vector<Pixel> all = corners(width, idx);
    const std::vector<Pixel> hull = fclass::pixelHull(width, idx);
    REQUIRE(hull.size() >= 4);
    CHECK(hull.front() == *std::min_element(all.begin(), all.end()));
    const size_t h = hull.size();
    for (size_t i = 0; i < h; ++i) {
      // Every hull corner is a pixel corner, and the outline turns strictly left there.
      CHECK(std::find(all.begin(), all.end(), hull[i]) != all.end());
      CHECK(fclass::turn(hull[i], hull[(i + 1) % h], hull[(i + 2) % h]) > 0);
      // No pixel corner lies right of an edge.
      for (const Pixel& p : all) CHECK(fclass::turn(hull[i], hull[(i + 1) % h], p) >= 0);
    }
  }
}

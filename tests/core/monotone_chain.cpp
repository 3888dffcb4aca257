#include "engine/core/monotone_chain.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <utility>

using fclass::monotoneChain;

namespace {
using P = std::pair<long, long>;
long turn(const P& o, const P& a, const P& b) {
  return (a.first - o.first) * (b.second - o.second) - (a.second - o.second) * (b.first - o.first);
}
std::vector<P> sorted(std::vector<P> p) {
  std::sort(p.begin(), p.end());
  return p;
}
}  // namespace

TEST_CASE("monotoneChain keeps the strict corners counter-clockwise from the first point") {
  // A 4 x 2 rectangle with points on its edges (collinear) and inside.
  const std::vector<P> pts =
      sorted({{0, 0}, {2, 0}, {4, 0}, {4, 1}, {4, 2}, {2, 2}, {0, 2}, {0, 1}, {1, 1}, {3, 1}});
  CHECK(monotoneChain(pts, turn, 0L) == std::vector<P>{{0, 0}, {4, 0}, {4, 2}, {0, 2}});
  // A triangle with one point just inside its long edge.
  const std::vector<P> tri = sorted({{0, 0}, {10, 0}, {5, 9}, {5, 1}});
  CHECK(monotoneChain(tri, turn, 0L) == std::vector<P>{{0, 0}, {10, 0}, {5, 9}});
}

TEST_CASE("monotoneChain drops corners within its collinearity margin, and passes short inputs") {
  // (1, 0.1) bends the edge from (0, 0) to (2, 0) by twice the area 0.2.
  auto cross = [](const std::pair<double, double>& o, const std::pair<double, double>& a,
                  const std::pair<double, double>& b) {
    return (a.first - o.first) * (b.second - o.second) -
           (a.second - o.second) * (b.first - o.first);
  };
  const std::vector<std::pair<double, double>> pts = {{0, 0}, {1, -0.1}, {2, 0}, {2, 1}};
  CHECK(monotoneChain(pts, cross, 0.0).size() == 4);
  CHECK(monotoneChain(pts, cross, 0.25) ==
        std::vector<std::pair<double, double>>{{0, 0}, {2, 0}, {2, 1}});
  const std::vector<P> two = {{0, 0}, {3, 1}};
  CHECK(monotoneChain(two, turn, 0L) == two);
  CHECK(monotoneChain(std::vector<P>{}, turn, 0L).empty());
}

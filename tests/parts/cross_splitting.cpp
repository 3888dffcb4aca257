// Splitting a flat cross-shaped part into its hub, the spine's arms and the lobes; flat
// parts of other shapes stay whole.
#include "engine/parts/cross_splitting.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "engine/parts/part_fitting.h"

using namespace fclass;

namespace {

/// Points every 4 mm on the union of axis-aligned rectangles [x0, x1] × [y0, y1] at
/// height z (object frame, m), each point once.
std::vector<Eigen::Vector3d> planform(const std::vector<Eigen::Vector4d>& rects, double z = 0.03) {
  std::vector<Eigen::Vector3d> pts;
  const double step = 0.004;
  for (int i = -100; i <= 100; ++i)
    for (int j = -100; j <= 100; ++j) {
      const double x = i * step, y = j * step;
      for (const Eigen::Vector4d& r : rects)
        if (x >= r(0) - 1e-9 && x <= r(1) + 1e-9 && y >= r(2) - 1e-9 && y <= r(3) + 1e-9) {
          pts.push_back({x, y, z});
          break;
        }
    }
  return pts;
}

CrossSplit split(const std::vector<Eigen::Vector3d>& pts) {
  std::vector<int> idx(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) idx[i] = static_cast<int>(i);
  const PrimitivePart part = fitPart(pts, idx, Eigen::Vector3d(0, -1.2, 0.8));
  return splitCross(pts, idx, part);
}

}  // namespace

TEST_CASE("cross_splitting: a flat cross is its hub, the spine's two arms and two lobes") {
  // A fuselage 0.32 m long and 4 cm wide along x, wings of 6 cm chord spanning 0.36 m
  // across it, ahead of its middle.
  const std::vector<Eigen::Vector3d> pts =
      planform({{-0.16, 0.16, -0.02, 0.02}, {0.0, 0.06, -0.18, 0.18}});
  const CrossSplit s = split(pts);
  REQUIRE(s.pieces.size() == 5);
  size_t total = 0;
  for (const std::vector<int>& piece : s.pieces) total += piece.size();
  CHECK(total == pts.size());
  // The narrower band (the fuselage) is the spine: the hub stands where the wings
  // cross it, the arms are its fore- and aft-body, the lobes the two wings.
  for (int i : s.pieces[0]) {
    CHECK(std::abs(pts[i].y()) <= 0.03);
    CHECK(pts[i].x() >= -0.01);
    CHECK(pts[i].x() <= 0.07);
  }
  for (int k : {1, 2})
    for (int i : s.pieces[k]) CHECK((pts[i].x() < 0.0 || pts[i].x() > 0.06));
  for (int k : {3, 4}) {
    for (int i : s.pieces[k]) CHECK(std::abs(pts[i].y()) > 0.02);
    CHECK(s.pieces[k].size() > 300);
  }
  CHECK(pts[s.pieces[3].front()].y() * pts[s.pieces[4].front()].y() < 0);  // one each side
  // Every arm and lobe touches the hub.
  int touching_hub = 0;
  for (const PieceBoundary& b : s.boundaries) {
    CHECK(b.a < b.b);
    CHECK(b.length > 0);
    touching_hub += b.a == 0;
  }
  CHECK(touching_hub == 4);
}

TEST_CASE("cross_splitting: a board, a T and an H stay whole") {
  // A board fills its rectangle.
  CHECK(split(planform({{-0.15, 0.15, -0.1, 0.1}})).pieces.empty());
  // A T: the crossing band at the stem's end, the stem does not run on past it.
  CHECK(split(planform({{-0.16, 0.16, -0.02, 0.02}, {0.10, 0.16, -0.18, 0.18}})).pieces.empty());
  // An H: two posts joined by a bar between their middles (legs and a stretcher).
  CHECK(split(planform({{-0.16, -0.12, -0.18, 0.18},
                        {0.12, 0.16, -0.18, 0.18},
                        {-0.12, 0.12, -0.015, 0.015}}))
            .pieces.empty());
}

TEST_CASE("cross_splitting: a cross with one lobe much smaller than the other stays whole") {
  // One wing cut to a stub: the lobes are no pair (a branch off a stem, a leg's stretcher
  // stub, stays one part).
  const std::vector<Eigen::Vector3d> pts =
      planform({{-0.16, 0.16, -0.02, 0.02}, {0.0, 0.06, -0.18, 0.07}});
  CHECK(split(pts).pieces.empty());
}

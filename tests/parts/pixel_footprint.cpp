// pixelFootprints on small pinhole grids: a pixel's footprint at its range and
// incidence, and the holes inside a surface counted with it, not those at an edge.
#include "engine/parts/pixel_footprint.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>

using Catch::Detail::Approx;
using namespace fclass;

namespace {

constexpr double kF = 500;  // px, focal length

/// A W x H grid looking at the plane z = depth(u) (m) straight on, every point of it an
/// object point (local index = scan index), normals toward the sensor.
struct Grid {
  Scan scan;
  std::vector<Eigen::Vector3f> normals;
  std::vector<int> scan_index, local_of;
  PinholeIntrinsics k{kF, kF, 0, 0, 0};
  Grid(int w, int h, double (*depth)(int)) {
    scan.width = w;
    scan.height = h;
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) {
        const double z = depth(u);
        scan.points.emplace_back(float(u * z / kF), float(v * z / kF), float(z));
        normals.emplace_back(0, 0, -1);
      }
  }
  void hole(int u, int v) {
    scan.points[size_t(v) * scan.width + u] = Eigen::Vector3f::Constant(NAN);
  }
  double totalArea() {
    scan_index.clear();
    local_of.assign(scan.points.size(), -1);
    for (size_t i = 0; i < scan.points.size(); ++i)
      if (scan.points[i].allFinite()) {
        local_of[i] = int(scan_index.size());
        scan_index.push_back(int(i));
      }
    const std::vector<double> a =
        pixelFootprints(scan, normals, k, scan_index, local_of, 0.004, 0.02);
    return std::accumulate(a.begin(), a.end(), 0.0);
  }
};

double oneMetre(int) { return 1.0; }
/// A step: columns 0-4 at 1 m, the rest at 2 m (a near surface's edge before a far one).
double step(int u) { return u < 5 ? 1.0 : 2.0; }

}  // namespace

TEST_CASE("pixelFootprints: a pixel at 1 m covers (1/f)^2, and a hole inside a surface counts") {
  const double pixel = 1.0 / (kF * kF);
  Grid g(10, 10, oneMetre);
  CHECK(g.totalArea() == Approx(100 * pixel).epsilon(1e-3));
  // Two lost returns inside the plane: their footprints go to their neighbours.
  g.hole(4, 4);
  g.hole(6, 3);
  CHECK(g.totalArea() == Approx(100 * pixel).epsilon(1e-3));
  // A lost patch of 3 x 3: its four corners have 5 seen neighbours and count, its sides'
  // middles (3) and its centre (none) do not: a lost patch is no dropout.
  Grid p(12, 12, oneMetre);
  for (int v = 5; v <= 7; ++v)
    for (int u = 5; u <= 7; ++u) p.hole(u, v);
  CHECK(p.totalArea() == Approx((144 - 9 + 4) * pixel).epsilon(1e-3));
}

TEST_CASE("pixelFootprints: a hole on a depth edge between two surfaces counts for neither") {
  Grid g(10, 6, step);
  const double before = g.totalArea();
  g.hole(4, 2);  // on the near side of the step: neighbours at 1 m and at 2 m
  g.hole(5, 3);
  // the two pixels' own footprints, at 1 m and at 2 m
  CHECK(g.totalArea() == Approx(before - (1.0 + 4.0) / (kF * kF)).epsilon(1e-3));
}

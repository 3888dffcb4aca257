#include "engine/io/scan_stride.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>

namespace {

/// A W×H grid whose pixel (v, u) is the point (u, v, 1 + v) with label 10·v + u.
fclass::Scan grid(int w, int h) {
  fclass::Scan s;
  s.width = w;
  s.height = h;
  s.sensor_origin = {0.5f, 0.25f, 0};
  s.source = "grid";
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      s.points.emplace_back(static_cast<float>(u), static_cast<float>(v), 1.0f + v);
      s.labels.push_back(10 * v + u);
    }
  return s;
}

}  // namespace

TEST_CASE("strideScan keeps every stride-th row and column of a grid", "[io]") {
  fclass::Scan s = grid(5, 3);
  s.points[2 * 5 + 2] = Eigen::Vector3f::Constant(NAN);  // a hole at (2, 2)
  const fclass::Scan d = fclass::strideScan(s, 2);
  CHECK(d.width == 3);
  CHECK(d.height == 2);
  REQUIRE(d.points.size() == 6);
  CHECK(d.organized());
  CHECK(d.labels == std::vector<std::int32_t>{0, 2, 4, 20, 22, 24});
  CHECK(d.points[1] == Eigen::Vector3f(2, 0, 1));
  CHECK(d.points[5] == Eigen::Vector3f(4, 2, 3));
  CHECK(fclass::Scan::isHole(d.points[4]));  // the hole stays a hole
  CHECK(d.validCount() == 5);
  CHECK(d.sensor_origin == Eigen::Vector3f(0.5f, 0.25f, 0));
  CHECK(d.source == "grid");
  CHECK(d.stride == 2);
  CHECK(fclass::strideScan(d, 2).stride == 4);  // strides compose
  // Stride 3 on a 7×7 grid: rows and columns 0, 3, 6.
  const fclass::Scan e = fclass::strideScan(grid(7, 7), 3);
  CHECK(e.width == 3);
  CHECK(e.height == 3);
  CHECK(e.labels == std::vector<std::int32_t>{0, 3, 6, 30, 33, 36, 60, 63, 66});
  CHECK(e.stride == 3);
}

TEST_CASE("strideScan keeps every stride²-th point of an unorganized scan", "[io]") {
  fclass::Scan s = grid(10, 1);  // height 1: unorganized
  s.labels.clear();
  const fclass::Scan d = fclass::strideScan(s, 2);
  CHECK(d.height == 1);
  CHECK(d.width == 3);
  REQUIRE(d.points.size() == 3);
  CHECK(d.points[0].x() == 0);
  CHECK(d.points[1].x() == 4);
  CHECK(d.points[2].x() == 8);
  CHECK(d.labels.empty());
}

TEST_CASE("strideScan at stride 1 is the scan itself and below 1 is refused", "[io]") {
  const fclass::Scan s = grid(4, 3);
  const fclass::Scan d = fclass::strideScan(s, 1);
  CHECK(d.points == s.points);
  CHECK(d.labels == s.labels);
  CHECK(d.width == 4);
  CHECK(d.height == 3);
  CHECK(d.stride == 1);
  REQUIRE_THROWS_AS(fclass::strideScan(s, 0), std::invalid_argument);
}

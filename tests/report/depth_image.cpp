#include "engine/report/depth_image.h"

#include <catch2/catch.hpp>
#include <limits>

TEST_CASE("depth colours run from warm near to dark blue far") {
  const fclass::Rgb near = fclass::depthColor(0.0), far = fclass::depthColor(1.0);
  CHECK(near.r == 255);
  CHECK(near.g == 236);
  CHECK(far.b == 110);
  CHECK(far.r == 40);
  CHECK(fclass::depthColor(-3).g == near.g);  // clamped
  CHECK(fclass::depthColor(7).b == far.b);
  const fclass::Rgb mid = fclass::depthColor(0.5);  // the third stop
  CHECK(mid.r == 220);
  CHECK(mid.g == 50);
}

TEST_CASE("a depth image shows the nearest return per block and black holes") {
  fclass::Scan s;
  s.width = 8;
  s.height = 4;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < 4; ++v) {
    for (int u = 0; u < 8; ++u) s.points.emplace_back(0.f, 0.f, 1.0f + 0.1f * u);
  }
  for (int v = 0; v < 4; ++v) {
    s.points[static_cast<size_t>(v) * 8 + 6] = {nan, nan, nan};
    s.points[static_cast<size_t>(v) * 8 + 7] = {nan, nan, nan};
  }
  const fclass::RgbImage full = fclass::depthImage(s, 100);
  REQUIRE(full.width == 8);
  REQUIRE(full.height == 4);
  CHECK(full.at(7, 0).r == 0);
  CHECK(full.at(7, 0).b == 0);
  // The points lie on a line, so no normal: the neutral 80 % shade of the depth colour.
  CHECK(full.at(0, 0).r == 204);  // nearest depth, 255 * 0.8
  CHECK(full.at(5, 3).b == 88);   // farthest depth, 110 * 0.8
  const fclass::RgbImage half = fclass::depthImage(s, 4);
  REQUIRE(half.width == 4);
  REQUIRE(half.height == 2);
  CHECK(half.at(3, 0).r == 0);    // block of holes
  CHECK(half.at(0, 1).r == 204);  // the block's nearest return
  fclass::Scan unorganized;
  unorganized.points.emplace_back(0.f, 0.f, 1.f);
  unorganized.width = 1;
  unorganized.height = 1;
  CHECK(fclass::depthImage(unorganized, 10).width == 1);
}

TEST_CASE("surfaces facing the sensor are bright, oblique ones darker") {
  // A wall at z = 2 facing the sensor and, right of it, a wall turned by 60 degrees.
  fclass::Scan s;
  s.width = 40;
  s.height = 20;
  for (int v = 0; v < 20; ++v) {
    for (int u = 0; u < 40; ++u) {
      const float x = 0.01f * (u - 20), y = 0.01f * (v - 10);
      const float z = u < 20 ? 2.0f : 2.0f + 1.7320508f * x;  // tan 60 deg
      s.points.emplace_back(x, y, z);
    }
  }
  const fclass::RgbImage img = fclass::depthImage(s, 40);
  const fclass::Rgb front = img.at(8, 10), oblique = img.at(32, 10);
  const fclass::Rgb c_front = fclass::depthColor(0.0);
  CHECK(front.r == Approx(c_front.r).margin(1));  // facing: full brightness
  CHECK(oblique.r < 0.85 * front.r);
}

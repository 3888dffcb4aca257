#include "engine/scanner/rng.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

TEST_CASE("Rng is reproducible and follows mt19937_64") {
  fclass::Rng a(42), b(42), c(43);
  std::mt19937_64 reference(42);
  const std::uint64_t first = reference();
  CHECK(a.next() == first);
  b.next();
  for (int i = 0; i < 100; ++i) CHECK(a.uniform01() == b.uniform01());
  fclass::Rng d(42);
  CHECK(d.next() != c.next());
  // mt19937_64's 10000th output is fixed by the C++ standard.
  std::mt19937_64 std_engine;  // default seed 5489
  fclass::Rng e(5489);
  for (int i = 0; i < 9999; ++i) e.next();
  CHECK(e.next() == 9981545732273789042ull);
}

TEST_CASE("Rng distributions have the right moments and ranges") {
  fclass::Rng rng(7);
  const int n = 200000;
  double sum = 0, sum2 = 0, usum = 0;
  double umin = 1, umax = 0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal();
    sum += x;
    sum2 += x * x;
    const double u = rng.uniform01();
    usum += u;
    umin = std::min(umin, u);
    umax = std::max(umax, u);
  }
  CHECK(sum / n == Approx(0.0).margin(0.01));
  CHECK(sum2 / n == Approx(1.0).margin(0.01));
  CHECK(usum / n == Approx(0.5).margin(0.005));
  CHECK(umin >= 0.0);
  CHECK(umax < 1.0);
  std::vector<int> hist(6, 0);
  for (int i = 0; i < 60000; ++i) {
    const auto k = rng.uniformInt(-2, 3);
    REQUIRE(k >= -2);
    REQUIRE(k <= 3);
    ++hist[static_cast<size_t>(k + 2)];
  }
  for (int h : hist) CHECK(h == Approx(10000).margin(400));
  CHECK(rng.uniformInt(5, 5) == 5);
  CHECK(rng.normal(10.0, 0.0) == 10.0);
}

TEST_CASE("deriveSeed gives distinct, fixed sub-stream seeds") {
  CHECK(fclass::deriveSeed(1, 0) != fclass::deriveSeed(1, 1));
  CHECK(fclass::deriveSeed(1, 0) != fclass::deriveSeed(2, 0));
  CHECK(fclass::deriveSeed(1, 5) == fclass::deriveSeed(1, 5));
  // SplitMix64's first output for state 0 is 0xE220A8397B1DCDAF.
  CHECK(fclass::deriveSeed(0, 0) == 0xE220A8397B1DCDAFull);
}

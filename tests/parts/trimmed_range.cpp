#include "engine/parts/trimmed_range.h"

#include <catch2/catch.hpp>

using fclass::trimmedRange;

TEST_CASE("trimmedRange drops the given fraction at each end, whatever the order") {
  // 0..99 shuffled by a fixed stride: trimming 5% drops 5 values at each end.
  std::vector<double> v;
  for (int i = 0; i < 100; ++i) v.push_back((i * 37) % 100);
  CHECK(trimmedRange(v, 0.05) == std::pair<double, double>{5, 94});
  CHECK(trimmedRange(v, 0.0) == std::pair<double, double>{0, 99});
  CHECK(trimmedRange({3.5}, 0.2) == std::pair<double, double>{3.5, 3.5});
  CHECK(trimmedRange({}, 0.1) == std::pair<double, double>{0, 0});
  // A trim past the middle gives the k-th smallest and k-th largest as they are.
  CHECK(trimmedRange({4, 1, 3, 2}, 0.8) == std::pair<double, double>{4, 1});
}

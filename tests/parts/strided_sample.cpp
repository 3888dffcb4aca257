#include "engine/parts/strided_sample.h"

#include <catch2/catch.hpp>

using fclass::stridedSample;

TEST_CASE("stridedSample keeps short lists whole and strides long ones from the first") {
  const std::vector<int> ten = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  CHECK(stridedSample(ten, 10) == ten);
  CHECK(stridedSample(ten, 50) == ten);
  // Stride 10/4 = 2.5: positions 0, 2.5, 5, 7.5 truncate to 0, 2, 5, 7.
  CHECK(stridedSample(ten, 4) == std::vector<int>{0, 2, 5, 7});
  CHECK(stridedSample(ten, 1) == std::vector<int>{0});
  CHECK(stridedSample(ten, 0).empty());
  CHECK(stridedSample(std::vector<int>{}, 3).empty());
  // Any element type: the same positions of a list of doubles.
  const std::vector<double> d = {0.5, 1.5, 2.5, 3.5, 4.5, 5.5, 6.5, 7.5, 8.5, 9.5};
  CHECK(stridedSample(d, 4) == std::vector<double>{0.5, 2.5, 5.5, 7.5});
}

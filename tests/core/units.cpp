#include "engine/core/units.h"

#include <catch2/catch.hpp>
#include <cmath>

using Catch::Detail::Approx;
using fclass::Dimension;

TEST_CASE("units convert to SI") {
  CHECK(fclass::findUnit("cm")->to_canonical == Approx(0.01));
  CHECK(fclass::findUnit("cm2")->to_canonical == Approx(1e-4));
  CHECK(fclass::findUnit("ml")->to_canonical == Approx(1e-6));
  CHECK(fclass::findUnit("deg")->to_canonical == Approx(M_PI / 180));
  CHECK(fclass::findUnit("deg")->dimension == Dimension::kAngle);
  CHECK_FALSE(fclass::findUnit("furlong").has_value());
}

TEST_CASE("unit symbols are grouped by dimension") {
  CHECK(fclass::unitSymbols(Dimension::kLength) == std::vector<std::string>{"m", "cm", "mm"});
  CHECK(fclass::unitSymbols(Dimension::kAngle) == std::vector<std::string>{"rad", "deg"});
  CHECK(std::string(fclass::canonicalUnit(Dimension::kArea)) == "m2");
}

TEST_CASE("scan length units are m, cm and mm only") {
  CHECK(*fclass::lengthUnitScale("mm") == Approx(0.001));
  CHECK_FALSE(fclass::lengthUnitScale("deg").has_value());
}

#include "engine/model/distribution.h"

#include <catch2/catch.hpp>
#include <cmath>

using Catch::Detail::Approx;
using fclass::Distribution;

TEST_CASE("a gaussian grades 1 at the mean and exp(-1/2) one sigma away") {
  Distribution d = Distribution::gaussian(0.45, 0.07);
  CHECK(d.grade(0.45) == Approx(1.0));
  CHECK(d.grade(0.52) == Approx(std::exp(-0.5)));
  CHECK(d.grade(0.38) == Approx(std::exp(-0.5)));
  CHECK(d.lower() == Approx(0.24));
  CHECK(d.upper() == Approx(0.66));
}

TEST_CASE("a uniform grades 1 inside its closed range and 0 outside") {
  Distribution d = Distribution::uniform(0.3, 0.65);
  CHECK(d.grade(0.3) == 1.0);
  CHECK(d.grade(0.5) == 1.0);
  CHECK(d.grade(0.65) == 1.0);
  CHECK(d.grade(0.29) == 0.0);
  CHECK(d.centre() == Approx(0.475));
}

TEST_CASE("a trapezoid ramps linearly from z1 to n1 and from n2 to z2") {
  Distribution d = Distribution::trapezoid(0.25, 0.35, 0.6, 0.8);
  CHECK(d.grade(0.2) == 0.0);
  CHECK(d.grade(0.3) == Approx(0.5));
  CHECK(d.grade(0.45) == 1.0);
  CHECK(d.grade(0.7) == Approx(0.5));
  CHECK(d.grade(0.85) == 0.0);
  CHECK(d.centre() == Approx(0.475));
}

TEST_CASE("a value grades 1 only at itself, and NaN grades 0 everywhere") {
  Distribution v = Distribution::value(0.3);
  CHECK(v.grade(0.3) == 1.0);
  CHECK(v.grade(0.31) == 0.0);
  CHECK(v.centre() == 0.3);
  CHECK(Distribution::uniform(0, 1).grade(std::nan("")) == 0.0);
}

TEST_CASE("kind checks explain what is wrong") {
  const auto& kinds = fclass::distributionKinds();
  CHECK(kinds.find("gaussian")->check({0.1, 0.0}) == "sigma must be > 0, got 0");
  CHECK(kinds.find("uniform")->check({0.6, 0.3}) ==
        "range [0.6, 0.3] is empty or inverted (min must be < max)");
  CHECK(kinds.find("trapezoid")->check({1, 3, 2, 4}) ==
        "trapezoid [1, 3, 2, 4] must satisfy z1 <= n1 <= n2 <= z2 with z1 < z2");
  CHECK(kinds.find("trapezoid")->check({1, 1, 2, 3}).empty());
  CHECK(kinds.ids() == std::vector<std::string>{"gaussian", "trapezoid", "uniform", "value"});
}

#include "engine/search/utility.h"

#include <catch2/catch.hpp>

using Catch::Detail::Approx;

TEST_CASE("eq. 1: futile work is half the work when the class is certain, all of it when not") {
  CHECK(fclass::futileWork(1.0, 2.0, 5.0) == Approx(5.0));
  CHECK(fclass::futileWork(0.0, 2.0, 5.0) == Approx(10.0));
  CHECK(fclass::futileWork(0.5, 1.0, 4.0) == Approx(3.0));
}

TEST_CASE("eq. 2: fewer expected realizations mean a higher utility") {
  // Fig. 5: two seat realizations beat five support-to-ground ones at equal W_r.
  CHECK(fclass::utility(0.1, 1.0, 2.0) > fclass::utility(0.1, 1.0, 5.0));
  CHECK(fclass::utility(0.1, 1.0, 2.0) == Approx(1.0 / (0.95 * 2.0)));
  CHECK(fclass::utility(0.3, 1.0, 0.0) > 1e300);
}

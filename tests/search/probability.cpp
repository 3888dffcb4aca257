#include "engine/search/probability.h"

#include <catch2/catch.hpp>

using Catch::Detail::Approx;

TEST_CASE("with no evidence the posterior is the prior") {
  CHECK(fclass::posterior({}, 0.1) == Approx(0.1));
}

TEST_CASE("eq. 3-5: evidence that is likelier for the class raises the posterior") {
  fclass::Likelihoods l;
  l = l.with(0.9, 0.3).with(0.95, 0.3);  // a seat, then a perpendicular back
  CHECK(l.plus == Approx(0.855));
  CHECK(l.minus == Approx(0.09));
  // 0.855*0.1 / (0.855*0.1 + 0.09*0.9)
  CHECK(fclass::posterior(l, 0.1) == Approx(0.0855 / (0.0855 + 0.081)));
  CHECK(fclass::posterior(fclass::Likelihoods{}.with(0.2, 0.8), 0.5) == Approx(0.2));
}

TEST_CASE("when both likelihoods vanish the prior is kept") {
  CHECK(fclass::posterior(fclass::Likelihoods{}.with(0, 0), 0.3) == Approx(0.3));
}

#include "engine/synth/distribution.h"

#include <catch2/catch.hpp>

#include "engine/core/error.h"

using fclass::synth::Distribution;

namespace {

Distribution parse(const std::string& yaml) {
  return Distribution::parse(YAML::Load(yaml), "r.yaml", "params.x");
}

std::string parseError(const std::string& yaml) {
  try {
    parse(yaml);
  } catch (const fclass::InputError& e) {
    return e.diagnostics().at(0).str();
  }
  return "";
}

}  // namespace

TEST_CASE("distribution forms parse and sample within their ranges") {
  fclass::Rng rng(3);
  const Distribution c = parse("0.45");
  CHECK(c.sample(rng) == 0.45);
  CHECK(c.str() == "0.45");
  const Distribution u = parse("{uniform: [0.42, 0.48]}");
  CHECK(u.str() == "uniform[0.42, 0.48]");
  const Distribution g = parse("{gaussian: {mean: 1, sigma: 0.1}}");
  const Distribution ch = parse("{choice: [3, 4]}");
  int threes = 0;
  double gsum = 0;
  for (int i = 0; i < 4000; ++i) {
    const double x = u.sample(rng);
    REQUIRE(x >= 0.42);
    REQUIRE(x <= 0.48);
    const double y = g.sample(rng);
    REQUIRE(y >= 0.7);
    REQUIRE(y <= 1.3);
    gsum += y;
    const double z = ch.sample(rng);
    REQUIRE((z == 3 || z == 4));
    threes += z == 3;
  }
  CHECK(gsum / 4000 == Approx(1.0).margin(0.01));
  CHECK(threes == Approx(2000).margin(150));
  CHECK(g.lowest() == Approx(0.7));
  CHECK(ch.highest() == 4);
}

TEST_CASE("every kind consumes the same amount of randomness") {
  fclass::Rng a(9), b(9);
  parse("1").sample(a);
  parse("{gaussian: {mean: 1, sigma: 2}}").sample(b);
  CHECK(a.next() == b.next());
}

TEST_CASE("bad distributions name the file, position and key") {
  CHECK(parseError("{uniform: [2, 1]}") == "r.yaml:1:11: params.x.uniform: lo must not exceed hi");
  CHECK(parseError("{gaussian: {mean: 1, sigma: 0}}") ==
        "r.yaml:1:29: params.x.gaussian.sigma: sigma must be > 0");
  CHECK(parseError("{poisson: 3}") ==
        "r.yaml:1:2: params.x: unknown distribution 'poisson' (known: choice, gaussian, uniform)");
  CHECK(parseError("abc") == "r.yaml:1:1: params.x: expected a number, got 'abc'");
  CHECK(parseError("{choice: []}") == "r.yaml:1:10: params.x.choice: expected a non-empty list");
  CHECK(parseError("{gaussian: {mean: 1, sigma: 2, skew: 1}}") ==
        "r.yaml:1:32: params.x.gaussian.skew: unknown key (expected mean, sigma)");
}

#include "engine/core/registry.h"

#include <catch2/catch.hpp>

TEST_CASE("a registry finds entries by id and lists ids sorted") {
  fclass::Registry<int> r;
  r.add("zeta", 1);
  r.add("alpha", 2);
  REQUIRE(r.find("alpha") != nullptr);
  CHECK(*r.find("alpha") == 2);
  CHECK(r.find("beta") == nullptr);
  CHECK(r.ids() == std::vector<std::string>{"alpha", "zeta"});
  CHECK(fclass::joinIds(r.ids()) == "alpha, zeta");
}

TEST_CASE("a registry refuses a duplicate id") {
  fclass::Registry<int> r;
  r.add("leg", 1);
  CHECK_THROWS_WITH(r.add("leg", 2), "duplicate registry id 'leg'");
}

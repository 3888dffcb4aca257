#include "engine/core/disjoint_sets.h"

#include <catch2/catch.hpp>

using namespace fclass;

TEST_CASE("disjoint sets: unite joins two sets under the second one's root") {
  DisjointSets s(5);
  for (int i = 0; i < 5; ++i) CHECK(s.find(i) == i);
  s.unite(0, 1);
  CHECK(s.find(0) == 1);
  s.unite(1, 3);
  CHECK(s.find(0) == 3);
  CHECK(s.find(1) == 3);
  s.unite(4, 2);
  CHECK(s.find(4) == 2);
  CHECK(s.find(3) != s.find(2));
  s.unite(2, 0);
  for (int i = 0; i < 5; ++i) CHECK(s.find(i) == 3);
}

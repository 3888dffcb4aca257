#include "engine/core/error.h"

#include <catch2/catch.hpp>

using fclass::Diagnostic;
using fclass::InputError;

TEST_CASE("a diagnostic prints file:line:column: key: message") {
  Diagnostic d{{"classes.d/chair.yaml", 12, 5}, "parts.seat.params.area", "sigma must be > 0"};
  CHECK(d.str() == "classes.d/chair.yaml:12:5: parts.seat.params.area: sigma must be > 0");
}

TEST_CASE("a diagnostic without position or key prints only what it has") {
  CHECK(Diagnostic{{"scan.pcd", 0, 0}, "", "no points"}.str() == "scan.pcd: no points");
  CHECK(Diagnostic{{}, "", "no points"}.str() == "no points");
}

TEST_CASE("an input error keeps every diagnostic and joins them one per line") {
  InputError e(
      {Diagnostic{{"a.yaml", 1, 1}, "x", "bad"}, Diagnostic{{"b.yaml", 2, 3}, "", "worse"}});
  REQUIRE(e.diagnostics().size() == 2);
  CHECK(std::string(e.what()) == "a.yaml:1:1: x: bad\nb.yaml:2:3: worse");
}

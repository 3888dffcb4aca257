#include "engine/io/xyz_reader.h"

#include <catch2/catch.hpp>

#include "engine/core/error.h"
#include "engine/io/scan_reader.h"
#include "tests/io/temp_dir.h"

using Catch::Contains;
using fclass::readScan;
using fclass::Scan;
using fclass::test::TempDir;

TEST_CASE("XYZ text with comments, commas, extra columns and holes", "[io][xyz]") {
  TempDir dir;
  const auto path = dir.write("p.xyz",
                              "# a comment\n\n1 2 3\n4,5,6 255 0 0\n// another\n7\t8\t9\nnan 1 "
                              "1\n0.5 0.5 0\n");
  fclass::ReadOptions opt;
  opt.units = "cm";
  const Scan s = readScan(path, opt);
  CHECK_FALSE(s.organized());
  REQUIRE(s.points.size() == 3);  // the NaN and the zero-depth lines are holes, dropped
  CHECK(s.points[1].x() == Approx(0.04f));
  CHECK(s.points[2].z() == Approx(0.09f));
}

TEST_CASE("bad XYZ files are clear errors", "[io][xyz]") {
  TempDir dir;
  SECTION("two numbers on a line") {
    const auto p = dir.write("b.xyz", "1 2 3\n4 5\n");
    REQUIRE_THROWS_WITH(readScan(p), Contains("b.xyz:2:4: expected 3 numbers (x y z), found 2"));
  }
  SECTION("a word") {
    const auto p = dir.write("w.xyz", "1 2 3\n4 five 6\n");
    REQUIRE_THROWS_WITH(readScan(p), Contains("w.xyz:2:3: 'five' is not a number"));
  }
  SECTION("empty") {
    const auto p = dir.write("e.xyz", "# nothing\n");
    REQUIRE_THROWS_WITH(readScan(p), Contains("e.xyz: has 0 points"));
  }
  SECTION("more than the limit") {
    const auto p = dir.write("m.xyz", "1 2 3\n1 2 3\n1 2 3\n");
    fclass::ReadOptions opt;
    opt.max_points = 2;
    REQUIRE_THROWS_WITH(readScan(p, opt),
                        Contains("m.xyz:3:1: has more than 2 points; the limit is 2"));
  }
  SECTION("NaN everywhere") {
    const auto p = dir.write("n.xyz", "nan nan nan\nnan 1 2\n");
    REQUIRE_THROWS_WITH(readScan(p), Contains("n.xyz: no valid point: all 2 points are NaN"));
  }
}

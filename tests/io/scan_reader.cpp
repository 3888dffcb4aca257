#include "engine/io/scan_reader.h"

#include <catch2/catch.hpp>

#include "engine/core/error.h"
#include "tests/io/temp_dir.h"

using Catch::Contains;
using fclass::readScan;
using fclass::test::TempDir;

TEST_CASE("readers are registered by extension", "[io]") {
  CHECK(fclass::scanReaders().ids() == std::vector<std::string>{"pcd", "ply", "xyz"});
}

TEST_CASE("readScan dispatches case-insensitively and rejects unknown formats", "[io]") {
  TempDir dir;
  const auto upper = dir.write("P.XYZ", "1 2 3\n");
  CHECK(readScan(upper).points.size() == 1);
  const auto obj = dir.write("m.obj", "v 1 2 3\n");
  REQUIRE_THROWS_WITH(readScan(obj),
                      Contains("m.obj: unknown scan format '.obj' (known: pcd, ply, xyz)"));
  REQUIRE_THROWS_WITH(readScan(dir.file("missing.pcd")), Contains("missing.pcd: no such file"));
  REQUIRE_THROWS_WITH(readScan(dir.file("")), Contains("is not a regular file"));
}

TEST_CASE("implausible coordinates are reported", "[io]") {
  TempDir dir;
  const auto p = dir.write("big.xyz", "1 2 3\n1e30 0 1\n");
  REQUIRE_THROWS_WITH(readScan(p), Contains("point 1 has the coordinate 1e+30 m"));
}

TEST_CASE("ReadOptions::IsValid names the field", "[io]") {
  fclass::ReadOptions opt;
  std::string why;
  CHECK(opt.IsValid(&why));
  opt.max_points = 0;
  CHECK_FALSE(opt.IsValid(&why));
  CHECK(why == "max_points: 0 must be at least 1");
}

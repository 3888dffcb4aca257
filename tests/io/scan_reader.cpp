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

TEST_CASE("readScan with a stride reads every stride-th row and column", "[io]") {
  TempDir dir;
  // A 4×2 organized grid whose valid points lie in columns 1 and 3 only.
  const auto odd = dir.write("odd.pcd",
                             "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                             "COUNT 1 1 1\nWIDTH 4\nHEIGHT 2\nPOINTS 8\nDATA ascii\n"
                             "nan nan nan\n1 0 1\nnan nan nan\n3 0 1\n"
                             "nan nan nan\n1 1 1\nnan nan nan\n3 1 2\n");
  fclass::ReadOptions opt;
  opt.stride = 1;
  CHECK(readScan(odd, opt).validCount() == 4);
  opt.stride = 2;  // columns 0 and 2: only holes
  REQUIRE_THROWS_WITH(
      readScan(odd, opt),
      Contains("odd.pcd: no valid point is left at stride 2 (4 valid of 8 before)"));
  // Unorganized: every fourth point at stride 2.
  const auto line = dir.write("line.xyz", "0 0 1\n1 0 1\n2 0 1\n3 0 1\n4 0 1\n5 0 1\n");
  const fclass::Scan s = readScan(line, opt);
  REQUIRE(s.points.size() == 2);
  CHECK(s.points[1].x() == 4);
  CHECK(s.width == 2);
  CHECK(s.height == 1);
}

TEST_CASE("ReadOptions::IsValid bounds the stride", "[io]") {
  fclass::ReadOptions opt;
  std::string why;
  opt.stride = 0;
  CHECK_FALSE(opt.IsValid(&why));
  CHECK(why == "stride: 0 must be in [1, 16]");
  opt.stride = 17;
  CHECK_FALSE(opt.IsValid(&why));
  CHECK(why == "stride: 17 must be in [1, 16]");
  opt.stride = 16;
  CHECK(opt.IsValid(&why));
}

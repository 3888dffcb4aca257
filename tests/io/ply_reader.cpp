#include "engine/io/ply_reader.h"

#include <catch2/catch.hpp>
#include <cstring>

#include "engine/core/error.h"
#include "engine/io/scan_reader.h"
#include "tests/io/temp_dir.h"

using Catch::Contains;
using fclass::readScan;
using fclass::Scan;
using fclass::test::TempDir;

namespace {

std::string floatBytes(float v, bool big_endian) {
  char b[4];
  std::memcpy(b, &v, 4);
  if (big_endian) std::swap(b[0], b[3]), std::swap(b[1], b[2]);
  return std::string(b, 4);
}

}  // namespace

TEST_CASE("ascii PLY with a grid from obj_info and a face element", "[io][ply]") {
  TempDir dir;
  const auto path = dir.write("g.ply",
                              "ply\nformat ascii 1.0\ncomment test\nobj_info num_cols 3\nobj_info "
                              "num_rows 2\nelement vertex 6\nproperty float x\nproperty float "
                              "y\nproperty float z\nproperty uchar red\nelement face 1\nproperty "
                              "list uchar int vertex_indices\nend_header\n"
                              "0 0 1 5\n0.1 0 1 5\n0.2 0 1.5 5\n0 0.1 nan 5\n0.1 0.1 0 5\n0.2 "
                              "0.1 2 5\n3 0 1 2\n");
  const Scan s = readScan(path);
  REQUIRE(s.organized());
  CHECK(s.width == 3);
  CHECK(s.height == 2);
  CHECK(s.validCount() == 4);
  CHECK(Scan::isHole(s.points[3]));
  CHECK(Scan::isHole(s.points[4]));
  CHECK(s.points[2].z() == Approx(1.5f));
  CHECK(s.points[5].x() == Approx(0.2f));
}

TEST_CASE("binary little and big endian PLY read alike, in mm", "[io][ply]") {
  TempDir dir;
  for (bool big : {false, true}) {
    std::string body;
    for (int i = 0; i < 4; ++i) {
      body += floatBytes(static_cast<float>(i) * 10, big);
      body += floatBytes(5, big);
      body += floatBytes(1000, big);
      // int label
      std::int32_t label = 7 + i;
      char b[4];
      std::memcpy(b, &label, 4);
      if (big) std::swap(b[0], b[3]), std::swap(b[1], b[2]);
      body += std::string(b, 4);
    }
    const auto path = dir.write(big ? "be.ply" : "le.ply",
                                std::string("ply\nformat ") +
                                    (big ? "binary_big_endian" : "binary_little_endian") +
                                    " 1.0\nelement vertex 4\nproperty float x\nproperty float "
                                    "y\nproperty float z\nproperty int label\nend_header\n" +
                                    body);
    fclass::ReadOptions opt;
    opt.units = "mm";
    const Scan s = readScan(path, opt);
    INFO(path);
    CHECK_FALSE(s.organized());
    REQUIRE(s.points.size() == 4);
    CHECK(s.points[3].x() == Approx(0.03f));
    CHECK(s.points[3].z() == Approx(1.0f));
    REQUIRE(s.labels.size() == 4);
    CHECK(s.labels[3] == 10);
  }
}

TEST_CASE("bad PLY files are clear errors", "[io][ply]") {
  TempDir dir;
  const std::string head =
      "ply\nformat binary_little_endian 1.0\nelement vertex 100\nproperty float x\nproperty "
      "float y\nproperty float z\nend_header\n";
  SECTION("truncated binary") {
    const auto p = dir.write("t.ply", head + std::string(120, '\0'));
    REQUIRE_THROWS_WITH(readScan(p), Contains("t.ply: the header promises 100 vertices (1200 "
                                              "bytes) but only 120 bytes follow the header"));
  }
  SECTION("huge vertex count") {
    const auto p = dir.write("h.ply",
                             "ply\nformat ascii 1.0\nelement vertex 50000000\nproperty float "
                             "x\nproperty float y\nproperty float z\nend_header\n1 2 3\n");
    REQUIRE_THROWS_WITH(readScan(p), Contains("h.ply: has 50000000 points; the limit is 20000000"));
  }
  SECTION("ascii value that is not a number") {
    const auto p = dir.write("n.ply",
                             "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty "
                             "float y\nproperty float z\nend_header\n1 2 3\n1 two 3\n");
    REQUIRE_THROWS_WITH(readScan(p), Contains("n.ply:9:1: 'two' is not a number"));
  }
  SECTION("missing z") {
    const auto p = dir.write("z.ply",
                             "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty "
                             "float y\nend_header\n1 2\n");
    REQUIRE_THROWS_WITH(readScan(p), Contains("the vertex element needs properties x, y and z"));
  }
  SECTION("grid that does not match") {
    const auto p = dir.write("g.ply",
                             "ply\nformat ascii 1.0\nobj_info num_cols 2\nobj_info num_rows "
                             "2\nelement vertex 3\nproperty float x\nproperty float y\nproperty "
                             "float z\nend_header\n1 2 3\n1 2 3\n1 2 3\n");
    REQUIRE_THROWS_WITH(readScan(p),
                        Contains("obj_info num_cols 2 × num_rows 2 does not match 3 vertices"));
  }
  SECTION("no header end") {
    const auto p = dir.write("e.ply", "ply\nformat ascii 1.0\nelement vertex 1\n");
    REQUIRE_THROWS_WITH(readScan(p), Contains("no end_header"));
  }
  SECTION("zero vertices") {
    const auto p = dir.write("0.ply",
                             "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty "
                             "float y\nproperty float z\nend_header\n");
    REQUIRE_THROWS_WITH(readScan(p), Contains("0.ply: has 0 points"));
  }
}

#include "engine/io/pcd_reader.h"

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "engine/core/error.h"
#include "engine/io/scan_reader.h"
#include "tests/io/temp_dir.h"

using Catch::Contains;
using fclass::InputError;
using fclass::readScan;
using fclass::Scan;
using fclass::test::TempDir;

namespace {

/// A 4×3 organized cloud: pixel (u, v) at (u·0.1, v·0.1, 1 + u·0.01); (1, 1) is NaN,
/// (2, 1) is at zero depth.
pcl::PointCloud<pcl::PointXYZ> gridCloud() {
  pcl::PointCloud<pcl::PointXYZ> c(4, 3);
  for (int v = 0; v < 3; ++v)
    for (int u = 0; u < 4; ++u) c.at(u, v) = pcl::PointXYZ(u * 0.1f, v * 0.1f, 1.0f + u * 0.01f);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  c.at(1, 1) = pcl::PointXYZ(nan, nan, nan);
  c.at(2, 1) = pcl::PointXYZ(0, 0, 0);
  c.is_dense = false;
  return c;
}

void checkGrid(const Scan& s, float scale) {
  REQUIRE(s.organized());
  CHECK(s.width == 4);
  CHECK(s.height == 3);
  CHECK(s.validCount() == 10);
  CHECK(Scan::isHole(s.points[1 * 4 + 1]));
  CHECK(Scan::isHole(s.points[1 * 4 + 2]));
  CHECK(s.points[2 * 4 + 3].x() == Approx(0.3f * scale));
  CHECK(s.points[2 * 4 + 3].y() == Approx(0.2f * scale));
  CHECK(s.points[2 * 4 + 3].z() == Approx(1.03f * scale));
}

const char* kHeader3 =
    "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";

/// `cloud` written as a.pcd (ascii), b.pcd (binary) and c.pcd (binary_compressed) in dir.
template <class Cloud>
std::vector<std::string> savedInEveryEncoding(const TempDir& dir, const Cloud& cloud) {
  const std::string a = dir.file("a.pcd"), b = dir.file("b.pcd"), c = dir.file("c.pcd");
  REQUIRE(pcl::io::savePCDFileASCII(a, cloud) == 0);
  REQUIRE(pcl::io::savePCDFileBinary(b, cloud) == 0);
  REQUIRE(pcl::io::savePCDFileBinaryCompressed(c, cloud) == 0);
  return {a, b, c};
}

}  // namespace

TEST_CASE("PCD ascii, binary and binary_compressed organized scans read alike", "[io][pcd]") {
  TempDir dir;
  const auto cloud = gridCloud();
  for (const std::string& path : savedInEveryEncoding(dir, cloud)) {
    INFO(path);
    const Scan s = readScan(path);
    checkGrid(s, 1.0f);
    CHECK(s.source == path);
    CHECK(s.labels.empty());
  }
}

TEST_CASE("PCD units scale coordinates and the viewpoint to metres", "[io][pcd]") {
  TempDir dir;
  auto cloud = gridCloud();
  cloud.sensor_origin_ = Eigen::Vector4f(10, 20, 30, 0);
  const std::string path = dir.file("cm.pcd");
  REQUIRE(pcl::io::savePCDFileBinary(path, cloud) == 0);
  fclass::ReadOptions opt;
  opt.units = "cm";
  const Scan s = readScan(path, opt);
  checkGrid(s, 0.01f);
  CHECK(s.sensor_origin.x() == Approx(0.1f));
  CHECK(s.sensor_origin.z() == Approx(0.3f));
  opt.units = "mm";
  CHECK(readScan(path, opt).points[3].z() == Approx(1.03e-3f));
  opt.units = "furlong";
  REQUIRE_THROWS_WITH(readScan(path, opt),
                      Contains("units: 'furlong' is not a length unit for scans (m, cm, mm)"));
}

TEST_CASE("unorganized PCD drops holes and keeps labels", "[io][pcd]") {
  TempDir dir;
  pcl::PointCloud<pcl::PointXYZL> cloud;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int i = 0; i < 5; ++i) {
    pcl::PointXYZL p;
    p.x = static_cast<float>(i);
    p.y = 0;
    p.z = i == 2 ? nan : 2.0f;
    p.label = static_cast<std::uint32_t>(10 + i);
    cloud.push_back(p);
  }
  cloud.is_dense = false;
  const std::string path = dir.file("l.pcd");
  REQUIRE(pcl::io::savePCDFileBinaryCompressed(path, cloud) == 0);
  const Scan s = readScan(path);
  CHECK_FALSE(s.organized());
  REQUIRE(s.points.size() == 4);
  CHECK(s.width == 4);
  CHECK(s.height == 1);
  REQUIRE(s.labels.size() == 4);
  CHECK(s.labels[2] == 13);
  CHECK(s.points[2].x() == 3.0f);
}

TEST_CASE("PCD fields around x, y, z and a label read the same in every encoding", "[io][pcd]") {
  TempDir dir;
  // x y z rgb label: the colour sits between the coordinates and the label.
  pcl::PointCloud<pcl::PointXYZRGBL> cloud(5, 2);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    auto& p = cloud[i];
    p.x = 0.25f * static_cast<float>(i);
    p.y = -0.5f + 0.125f * static_cast<float>(i);
    p.z = 1.5f + 0.0625f * static_cast<float>(i);
    p.r = static_cast<std::uint8_t>(20 * i);
    p.label = static_cast<std::uint32_t>(100 + 7 * i);
  }
  cloud.sensor_origin_ = Eigen::Vector4f(0.5f, -1.25f, 2, 0);
  for (const std::string& path : savedInEveryEncoding(dir, cloud)) {
    INFO(path);
    const Scan s = readScan(path);
    REQUIRE(s.organized());
    REQUIRE(s.points.size() == 10);
    REQUIRE(s.labels.size() == 10);
    CHECK(s.points[7] == Eigen::Vector3f(1.75f, 0.375f, 1.9375f));
    CHECK(s.labels[7] == 149);
    CHECK(s.sensor_origin == Eigen::Vector3f(0.5f, -1.25f, 2));
  }
}

TEST_CASE("PCD with 8-byte coordinates and a 2-byte signed label", "[io][pcd]") {
  TempDir dir;
  const std::string path = dir.file("f8.pcd");
  {
    std::ofstream f(path, std::ios::binary);
    f << "VERSION 0.7\nFIELDS label x y z\nSIZE 2 8 8 8\nTYPE I F F F\nCOUNT 1 1 1 1\n"
         "WIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA binary\n";
    for (int i = 0; i < 3; ++i) {
      const std::int16_t label = static_cast<std::int16_t>(-2 + i);
      const double xyz[3] = {0.1 * i, 0.2, 1.0 + 0.3 * i};
      f.write(reinterpret_cast<const char*>(&label), 2);
      f.write(reinterpret_cast<const char*>(xyz), 24);
    }
  }
  const Scan s = readScan(path);
  REQUIRE(s.points.size() == 3);
  CHECK(s.points[2] == Eigen::Vector3f(0.2f, 0.2f, 1.6f));
  REQUIRE(s.labels.size() == 3);
  CHECK(s.labels[0] == -2);
  CHECK(s.labels[2] == 0);
}

TEST_CASE("PCD headers that lie are clear errors", "[io][pcd]") {
  TempDir dir;
  SECTION("more points promised than the binary data holds") {
    std::string body(10 * 12, '\0');
    const auto p =
        dir.write("lie.pcd", std::string(kHeader3) +
                                 "WIDTH 1000\nHEIGHT 1\nPOINTS 1000\nDATA binary\n" + body);
    REQUIRE_THROWS_WITH(readScan(p), Contains("lie.pcd: the header promises 1000 points (12000 "
                                              "bytes) but only 120 bytes follow the header"));
  }
  SECTION("ascii with fewer lines than POINTS") {
    const auto p =
        dir.write("few.pcd", std::string(kHeader3) +
                                 "WIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA ascii\n1 2 3\n4 5 6\n");
    REQUIRE_THROWS_WITH(readScan(p),
                        Contains("the header promises 3 points but the file holds 2 data lines"));
  }
  SECTION("ascii line with a missing value") {
    const auto p =
        dir.write("short.pcd",
                  std::string(kHeader3) + "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n1 2 3\n4 5\n");
    REQUIRE_THROWS_WITH(readScan(p),
                        Contains("short.pcd:12:1: data line has 2 values; FIELDS/COUNT need 3"));
  }
  SECTION("ascii with more lines than POINTS") {
    const auto p =
        dir.write("many.pcd", std::string(kHeader3) +
                                  "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n4 5 6\n");
    REQUIRE_THROWS_WITH(
        readScan(p), Contains("the header promises 1 points but the file holds more data lines"));
  }
  SECTION("ascii value that is not a number") {
    const auto p =
        dir.write("word.pcd", std::string(kHeader3) +
                                  "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n1 2 3\n4 five 6\n");
    REQUIRE_THROWS_WITH(readScan(p),
                        Contains("word.pcd:12:1: field 'y' value 'five' is not a number"));
  }
  SECTION("VIEWPOINT that is not a pose") {
    const auto p = dir.write("view.pcd", std::string(kHeader3) +
                                             "WIDTH 1\nHEIGHT 1\nVIEWPOINT 0 0 x 1 0 0 0\nPOINTS "
                                             "1\nDATA ascii\n1 2 3\n");
    REQUIRE_THROWS_WITH(readScan(p), Contains("view.pcd:9:1: VIEWPOINT value 'x' is not a number"));
  }
  SECTION("impossible field sizes") {
    const auto p = dir.write("size.pcd",
                             "FIELDS x y z\nSIZE 2 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT "
                             "1\nPOINTS 1\nDATA binary\n" +
                                 std::string(10, '\0'));
    REQUIRE_THROWS_WITH(readScan(p), Contains("field 'x' has SIZE 2, impossible for TYPE F"));
  }
  SECTION("field lists of different lengths") {
    const auto p = dir.write("len.pcd",
                             "FIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nHEIGHT 1\nPOINTS "
                             "1\nDATA ascii\n1 2 3\n");
    REQUIRE_THROWS_WITH(readScan(p), Contains("SIZE lists 2 entries for 3 FIELDS"));
  }
  SECTION("WIDTH × HEIGHT not POINTS") {
    const auto p = dir.write(
        "wh.pcd", std::string(kHeader3) + "WIDTH 2\nHEIGHT 2\nPOINTS 3\nDATA ascii\n1 2 3\n");
    REQUIRE_THROWS_WITH(readScan(p), Contains("WIDTH 2 × HEIGHT 2 does not match POINTS 3"));
  }
  SECTION("no z field") {
    const auto p = dir.write("noz.pcd",
                             "FIELDS x y\nSIZE 4 4\nTYPE F F\nCOUNT 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS "
                             "1\nDATA ascii\n1 2\n");
    REQUIRE_THROWS_WITH(readScan(p), Contains("has no field 'z'"));
  }
  SECTION("0 points") {
    const auto p =
        dir.write("zero.pcd", std::string(kHeader3) + "WIDTH 0\nHEIGHT 1\nPOINTS 0\nDATA binary\n");
    REQUIRE_THROWS_WITH(readScan(p), Contains("zero.pcd: has 0 points"));
  }
  SECTION("50 million points") {
    const auto p = dir.write("huge.pcd", std::string(kHeader3) +
                                             "WIDTH 50000000\nHEIGHT 1\nPOINTS 50000000\nDATA "
                                             "binary\n" +
                                             std::string(64, '\0'));
    REQUIRE_THROWS_WITH(readScan(p),
                        Contains("huge.pcd: has 50000000 points; the limit is 20000000"));
  }
  SECTION("not a PCD file at all") {
    const auto p = dir.write("text.pcd", "hello world\n");
    REQUIRE_THROWS_WITH(readScan(p), Contains("text.pcd:1:1: unknown PCD header entry 'hello'"));
  }
}

TEST_CASE("truncated and corrupt compressed PCD are errors, not crashes", "[io][pcd]") {
  TempDir dir;
  pcl::PointCloud<pcl::PointXYZ> cloud(64, 48);
  for (std::size_t i = 0; i < cloud.size(); ++i)
    cloud[i] = pcl::PointXYZ(static_cast<float>(i % 64) * 0.01f, static_cast<float>(i / 64) * 0.01f,
                             1.0f + 0.001f * static_cast<float>(i % 7));
  const std::string good = dir.file("good.pcd");
  REQUIRE(pcl::io::savePCDFileBinaryCompressed(good, cloud) == 0);
  const auto size = std::filesystem::file_size(good);
  SECTION("truncated") {
    std::filesystem::resize_file(good, size - 100);
    REQUIRE_THROWS_WITH(readScan(good), Contains("(truncated file)"));
  }
  SECTION("garbage inside the compressed block") {
    {
      std::fstream f(good, std::ios::in | std::ios::out | std::ios::binary);
      f.seekp(static_cast<std::streamoff>(size) - 200);
      const std::string junk(150, '\x7f');
      f.write(junk.data(), static_cast<std::streamsize>(junk.size()));
    }
    REQUIRE_THROWS_AS(readScan(good), InputError);
  }
}

TEST_CASE("a compressed block too small for what it claims is refused before unpacking",
          "[io][pcd]") {
  TempDir dir;
  std::string body(8, '\0');
  const std::uint32_t sizes[2] = {10, 12000000};
  std::memcpy(body.data(), sizes, 8);
  body += std::string(10, '\x01');
  const auto p = dir.write("bomb.pcd", std::string(kHeader3) +
                                           "WIDTH 1000000\nHEIGHT 1\nPOINTS 1000000\nDATA "
                                           "binary_compressed\n" +
                                           body);
  REQUIRE_THROWS_WITH(readScan(p),
                      Contains("bomb.pcd: the compressed block of 10 bytes cannot unpack to "
                               "12000000 bytes"));
}

TEST_CASE("unsigned 32-bit labels wrap to signed ones and wider ones must fit", "[io][pcd]") {
  TempDir dir;
  auto file = [&](const std::string& name, const char* type, int size, std::uint64_t label) {
    std::string f = "VERSION 0.7\nFIELDS x y z label\nSIZE 4 4 4 " + std::to_string(size) +
                    "\nTYPE F F F " + type +
                    "\nCOUNT 1 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA binary\n";
    const float xyz[3] = {0.1f, 0.2f, 1.0f};
    f.append(reinterpret_cast<const char*>(xyz), 12);
    f.append(reinterpret_cast<const char*>(&label), static_cast<std::size_t>(size));
    return dir.write(name, f);
  };
  CHECK(readScan(file("u4.pcd", "U", 4, 0xFFFFFFFFu)).labels == std::vector<std::int32_t>{-1});
  CHECK(readScan(file("u4b.pcd", "U", 4, 7)).labels == std::vector<std::int32_t>{7});
  CHECK(readScan(file("i8.pcd", "I", 8, 12)).labels == std::vector<std::int32_t>{12});
  REQUIRE_THROWS_WITH(readScan(file("u8.pcd", "U", 8, 1ull << 40)),
                      Contains("u8.pcd: label 1099511627776.000000 is outside the 32-bit range"));
}

TEST_CASE("a PCD of NaN only is an error", "[io][pcd]") {
  TempDir dir;
  pcl::PointCloud<pcl::PointXYZ> cloud(8, 6);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (auto& p : cloud) p = pcl::PointXYZ(nan, nan, nan);
  cloud.is_dense = false;
  const std::string path = dir.file("nan.pcd");
  REQUIRE(pcl::io::savePCDFileBinary(path, cloud) == 0);
  REQUIRE_THROWS_WITH(readScan(path),
                      Contains("nan.pcd: no valid point: all 48 points are NaN or at zero depth"));
}

TEST_CASE("the real MOSD and PCL tutorial frames read with their grids", "[io][pcd][real]") {
  const Scan mosd = readScan("../shared/data/real/mosd/learn33_o5.pcd");
  CHECK(mosd.organized());
  CHECK(mosd.width == 640);
  CHECK(mosd.height == 480);
  CHECK(mosd.validCount() > 10000);
  CHECK(mosd.validCount() < 20000);  // manifest: crop_pts=14905
  const Scan milk = readScan("../shared/data/real/pcl/milk.pcd");
  CHECK_FALSE(milk.organized());
  CHECK(milk.points.size() == 12575);
}

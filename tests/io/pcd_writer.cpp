#include "engine/io/pcd_writer.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "engine/core/error.h"

namespace {

std::string tempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "fclass_test_pcd_writer";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fclass::Scan gridScan() {
  fclass::Scan s;
  s.width = 4;
  s.height = 3;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int i = 0; i < 12; ++i) {
    s.points.emplace_back(0.1f * i, -0.2f * i, 1.0f + i);
    s.labels.push_back(i % 3 == 0 ? -1 : i);
  }
  s.points[5] = Eigen::Vector3f(nan, nan, nan);
  s.sensor_origin = Eigen::Vector3f(0.5f, -1.0f, 2.0f);
  return s;
}

}  // namespace

TEST_CASE("an organized scan with labels round-trips through PCL") {
  const fclass::Scan scan = gridScan();
  const std::string path = tempPath("labels.pcd");
  fclass::writePcd(scan, path, true);
  const std::string bytes = slurp(path);
  CHECK(bytes.find("FIELDS x y z label") != std::string::npos);
  CHECK(bytes.find("TYPE F F F I") != std::string::npos);
  CHECK(bytes.find("WIDTH 4\nHEIGHT 3\nVIEWPOINT 0.5 -1 2 1 0 0 0\nPOINTS 12") !=
        std::string::npos);
  CHECK(bytes.find("DATA binary_compressed") != std::string::npos);

  pcl::PCLPointCloud2 cloud;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  REQUIRE(pcl::io::loadPCDFile(path, cloud, origin, orientation) == 0);
  CHECK(cloud.width == 4);
  CHECK(cloud.height == 3);
  CHECK(origin.head<3>().isApprox(Eigen::Vector3f(0.5f, -1.0f, 2.0f)));
  REQUIRE(cloud.fields.size() == 4);
  CHECK(cloud.fields[3].name == "label");
  CHECK(cloud.fields[3].datatype == pcl::PCLPointField::INT32);
  for (int i = 0; i < 12; ++i) {
    const std::uint8_t* p = cloud.data.data() + static_cast<size_t>(i) * cloud.point_step;
    float z;
    std::int32_t label;
    std::memcpy(&z, p + cloud.fields[2].offset, 4);
    std::memcpy(&label, p + cloud.fields[3].offset, 4);
    CHECK(label == scan.labels[static_cast<size_t>(i)]);
    if (i == 5) {
      CHECK(std::isnan(z));
    } else {
      CHECK(z == scan.points[static_cast<size_t>(i)].z());
    }
  }
}

TEST_CASE("without labels only x y z are written, and the bytes are reproducible") {
  const fclass::Scan scan = gridScan();
  const std::string a = tempPath("a.pcd"), b = tempPath("b.pcd");
  fclass::writePcd(scan, a, false);
  fclass::writePcd(scan, b, false);
  const std::string bytes = slurp(a);
  CHECK(bytes.find("FIELDS x y z\n") != std::string::npos);
  CHECK(bytes == slurp(b));
}

TEST_CASE("writing errors") {
  fclass::Scan bad = gridScan();
  bad.width = 5;
  CHECK_THROWS_AS(fclass::writePcd(bad, tempPath("bad.pcd"), false), std::invalid_argument);
  fclass::Scan short_labels = gridScan();
  short_labels.labels.pop_back();
  CHECK_THROWS_AS(fclass::writePcd(short_labels, tempPath("bad.pcd"), true), std::invalid_argument);
  CHECK_THROWS_WITH(fclass::writePcd(gridScan(), "/nonexistent_fclass_dir/x.pcd", false),
                    "/nonexistent_fclass_dir/x.pcd: cannot write PCD file: directory "
                    "/nonexistent_fclass_dir does not exist");
}

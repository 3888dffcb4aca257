// The low level on every real scan of ../shared/data/real/manifest.csv.
#include "engine/lowlevel/low_level.h"

#include <catch2/catch.hpp>
#include <fstream>
#include <regex>
#include <sstream>

#include "engine/core/error.h"
#include "engine/io/scan_reader.h"

using fclass::LowLevelOptions;

namespace {

struct Row {
  std::string file, units, up, notes;
};

std::vector<Row> manifest(const std::string& path) {
  std::ifstream in(path);
  std::vector<Row> rows;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> cols;
    std::string cur;
    bool quoted = false;
    for (char c : line) {
      if (c == '"')
        quoted = !quoted;
      else if (c == ',' && !quoted)
        cols.push_back(cur), cur.clear();
      else
        cur += c;
    }
    cols.push_back(cur);
    if (cols.size() >= 8) rows.push_back({cols[0], cols[4], cols[5], cols[7]});
  }
  return rows;
}

}  // namespace

TEST_CASE("every real scan: ground found along the manifest's normal, object isolated",
          "[lowlevel][real]") {
  const std::string dir = "../shared/data/real/";
  const auto rows = manifest(dir + "manifest.csv");
  REQUIRE(rows.size() == 70);
  const std::regex normal_re(R"((table_n|floor_n)=\(([-0-9.]+) ([-0-9.]+) ([-0-9.]+)\))");
  const std::regex pts_re(R"(object_pts=(\d+))");
  int with_ground = 0, checked_normals = 0, checked_counts = 0;
  for (const Row& row : rows) {
    INFO(row.file);
    fclass::ReadOptions ro;
    ro.units = row.units;
    const fclass::Scan scan = fclass::readScan(dir + row.file, ro);
    LowLevelOptions lo;
    if (row.up != "ground") {
      std::stringstream ss(row.up);
      double x, y, z;
      char c;
      ss >> x >> c >> y >> c >> z;
      lo.up = Eigen::Vector3d(x, y, z);
    }
    const auto r = fclass::runLowLevel(scan, lo);
    REQUIRE_FALSE(r.clusters.empty());
    CHECK(r.regions.size() >= 1);
    if (row.up == "ground") {
      ++with_ground;
      CHECK(r.ground.found);
      CHECK(r.ground.source == fclass::UpSource::kSupportPlane);
      std::smatch m;
      if (std::regex_search(row.notes, m, normal_re)) {
        ++checked_normals;
        const Eigen::Vector3d ref(std::stod(m[2]), std::stod(m[3]), std::stod(m[4]));
        const double angle =
            std::acos(std::min(1.0, ref.normalized().dot(r.ground.normal))) * 180 / M_PI;
        CHECK(angle < 5.0);
      }
      if (std::regex_search(row.notes, m, pts_re)) {
        ++checked_counts;
        const double ratio = static_cast<double>(r.object_indices.size()) / std::stod(m[1]);
        CHECK(ratio > 0.4);
        CHECK(ratio < 2.0);
      }
    } else {
      // No support plane in these scans: the given up is used as is.
      CHECK(r.ground.source == fclass::UpSource::kGiven);
      CHECK(r.ground.normal.isApprox(lo.up->normalized()));
      CHECK(r.object_indices.size() > 0.9 * scan.validCount());
    }
  }
  CHECK(with_ground == 67);
  CHECK(checked_normals == 67);
  CHECK(checked_counts == 64);
}

TEST_CASE("scans with too few points or bad options are input errors", "[lowlevel]") {
  fclass::Scan s;
  for (int i = 0; i < 10; ++i) s.points.emplace_back(0.01f * i, 0, 1);
  s.width = 10;
  s.height = 1;
  REQUIRE_THROWS_WITH(fclass::runLowLevel(s, LowLevelOptions{}),
                      Catch::Contains("only 10 valid points: too few to find an object"));
  LowLevelOptions bad;
  bad.smooth_angle_deg = 120;
  REQUIRE_THROWS_WITH(
      fclass::runLowLevel(s, bad),
      Catch::Contains("low-level options: smooth_angle_deg: 120 must be in (0, 90)"));
}

TEST_CASE("LowLevelOptions::IsValid names the field, the value and the bound", "[lowlevel]") {
  LowLevelOptions o;
  std::string why;
  CHECK(o.IsValid(&why));
  o.up = Eigen::Vector3d::Zero();
  CHECK_FALSE(o.IsValid(&why));
  CHECK(why == "up: must be a finite non-zero vector");
  o.up.reset();
  o.normal_max_window = 1;
  CHECK_FALSE(o.IsValid(&why));
  CHECK(why == "normal_max_window: 1 must be in [normal_min_window, 50] px");
  o = LowLevelOptions{};
  o.jump_threshold_base = 0;
  CHECK_FALSE(o.IsValid(&why));
  CHECK(why == "jump_threshold_base: 0 must be > 0 m");
  o = LowLevelOptions{};
  o.crease_angle_deg = 5;  // below smooth_angle_deg (10)
  CHECK_FALSE(o.IsValid(&why));
  CHECK(why == "crease_angle_deg: 5 must be in [smooth_angle_deg, 90)");
}

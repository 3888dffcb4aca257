// End-to-end tests of `fclass segment`.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/cli/run_fclass.h"

using fclass::test::readFile;
using fclass::test::runFclass;

namespace {

const std::string kMug = std::string(FCLASS_SOURCE_DIR) + "/../shared/data/cad/mug_beer.pcd";

std::string tempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "fclass_test_cli_segment";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

}  // namespace

TEST_CASE("fclass segment: a missing or unreadable scan is exit 2 with one line") {
  const auto missing = runFclass("segment /nonexistent/scan.pcd");
  CHECK(missing.exit_code == 2);
  CHECK(missing.err.find("/nonexistent/scan.pcd") != std::string::npos);
  CHECK(std::count(missing.err.begin(), missing.err.end(), '\n') == 1);
  const std::string bad = tempPath("bad.pcd");
  std::ofstream(bad)
      << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nWIDTH 10\nPOINTS 3\nDATA ascii\n1 2\n";
  const auto garbage = runFclass("segment " + bad);
  CHECK(garbage.exit_code == 2);
  CHECK(garbage.err.find("bad.pcd") != std::string::npos);
  CHECK(runFclass("segment " + kMug + " --up sideways").exit_code == 2);
  CHECK(runFclass("segment " + kMug + " --units furlong").exit_code == 2);
  CHECK(runFclass("segment").exit_code == 2);
}

TEST_CASE("fclass segment --json has the contract's fields, deterministically") {
  const auto r = runFclass("segment " + kMug + " --json");
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["scan"].get<std::string>().find("mug_beer.pcd") != std::string::npos);
  CHECK(j["ground"]["found"] == true);
  REQUIRE(j["primitives"].is_array());
  REQUIRE(j["primitives"].size() >= 2);
  for (const auto& p : j["primitives"]) {
    for (const char* k : {"id", "kind", "deformed", "points", "cluster", "centroid", "axes",
                          "extents", "direction", "length", "thickness", "area", "deformation",
                          "convexity", "min_z", "max_z", "quadric", "representative_points"})
      CHECK(p.contains(k));
    const size_t n = p["representative_points"].size();
    CHECK((n == 3 || n == 9));
    CHECK((p["kind"] == "stick" || p["kind"] == "plate"));
  }
  CHECK(j["primitives"][0]["id"] == 0);
  CHECK(j["relations"].is_array());
  CHECK(j["blobs"].is_array());
  REQUIRE(j["containers"].size() >= 1);
  CHECK(j["containers"][0]["aperture_found"] == true);
  CHECK(j["timing_ms"].contains("segment"));
  // Byte-for-byte the same apart from the clock.
  nlohmann::json a = j, b = nlohmann::json::parse(runFclass("segment " + kMug + " --json").out);
  a.erase("timing_ms");
  b.erase("timing_ms");
  CHECK(a.dump() == b.dump());
}

TEST_CASE("fclass segment writes a coloured PLY and a PNG, and prints a table") {
  const std::string ply = tempPath("mug.ply"), png = tempPath("mug.png");
  std::filesystem::remove(ply);
  std::filesystem::remove(png);
  const auto r = runFclass("segment " + kMug + " --ply " + ply + " --png " + png);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("ground found") != std::string::npos);
  CHECK(r.out.find("container 0") != std::string::npos);
  const std::string p = readFile(ply);
  REQUIRE(p.size() > 200);
  CHECK(p.rfind("ply\nformat binary_little_endian 1.0\n", 0) == 0);
  CHECK(p.find("property uchar red") != std::string::npos);
  CHECK(p.find("property int part") != std::string::npos);
  const std::string img = readFile(png);
  REQUIRE(img.size() > 8);
  CHECK(img.substr(1, 3) == "PNG");
  CHECK(runFclass("segment " + kMug + " --png /nonexistent/dir/x.png").exit_code == 2);
}

TEST_CASE("fclass segment says when isolation parted or joined clusters (real Kinect frames)") {
  const std::string mosd = std::string(FCLASS_SOURCE_DIR) + "/../shared/data/real/mosd/";
  // learn17_o3: a lower box stands flush against the labelled one.
  const auto flush = runFclass("segment " + mosd + "learn17_o3.pcd");
  REQUIRE(flush.exit_code == 0);
  CHECK(flush.out.find("2 cluster(s) (1 touching neighbour(s) parted at a seam), ") !=
        std::string::npos);
  // learn28_o3: a nearer object hides the middle of the labelled one.
  const auto cut = runFclass("segment " + mosd + "learn28_o3.pcd --json");
  REQUIRE(cut.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(cut.out);
  CHECK(j["isolation"]["parted_at_seams"] == 0);
  CHECK(j["isolation"]["joined_across_occluders"] == 1);
  CHECK(j["clusters"].size() == 1);
  // A mug alone on its table: nothing to refine, nothing said.
  const auto alone = runFclass("segment " + kMug);
  CHECK(alone.out.find("cluster(s), ") != std::string::npos);
  CHECK(alone.out.find("parted") == std::string::npos);
}

TEST_CASE("fclass segment and classify --stride process a coarser grid of a real frame") {
  // A Kinect frame (PCL's test data): at stride 2 a quarter of the points remain and the
  // handle is still its own part; at stride 3 the handle is lost.
  const std::string mug = std::string(FCLASS_SOURCE_DIR) + "/../shared/data/real/pcl/tsm_mug.pcd";
  const auto full = runFclass("segment " + mug + " --json");
  const auto half = runFclass("segment " + mug + " --stride 2 --json");
  REQUIRE(full.exit_code == 0);
  REQUIRE(half.exit_code == 0);
  CHECK(nlohmann::json::parse(full.out)["points"] == 15515);
  CHECK(nlohmann::json::parse(half.out)["points"] == 3879);
  CHECK(nlohmann::json::parse(full.out)["grid"] ==
        nlohmann::json({{"width", 640}, {"height", 480}, {"stride", 1}}));
  CHECK(nlohmann::json::parse(half.out)["grid"] ==
        nlohmann::json({{"width", 320}, {"height", 240}, {"stride", 2}}));
  CHECK(runFclass("segment " + mug + " --stride 2")
            .out.find("tsm_mug.pcd: ground found, 2 cluster(s), 3832 object points at stride 2, 5 "
                      "parts\n") != std::string::npos);
  // The same five parts (the thresholds in points are divided by the stride).
  CHECK(nlohmann::json::parse(full.out)["primitives"].size() == 5);
  CHECK(nlohmann::json::parse(half.out)["primitives"].size() == 5);
  const auto classify2 = runFclass("classify " + mug + " --stride 2 --no-timing");
  CHECK(classify2.out.find("classification: mug (grade 0.92)") != std::string::npos);
  const auto classify3 = runFclass("classify " + mug + " --stride 3 --no-timing");
  CHECK(classify3.out.find("classification: glass") != std::string::npos);
  const auto zero = runFclass("segment " + mug + " --stride 0");
  CHECK(zero.exit_code == 2);
  CHECK(zero.err == "fclass: --stride: Value 0 not in range 1 to 16\n");
}

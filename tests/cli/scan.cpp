// End-to-end tests of `fclass scan`.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "tests/cli/run_fclass.h"

namespace {

std::string tempDir() {
  const auto dir = std::filesystem::temp_directory_path() / "fclass_test_cli_scan";
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string writeText(const std::string& name, const std::string& text) {
  const std::string path = tempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// A 0.4 x 0.6 x 0.4 m box (y up) as two OBJ objects: bottom half and top half.
std::string boxObj() {
  std::string s;
  for (int half = 0; half < 2; ++half) {
    const double y0 = 0.3 * half, y1 = y0 + 0.3;
    s += "o part" + std::to_string(half) + "\n";
    for (int k = 0; k < 8; ++k) {
      s += "v " + std::to_string((k & 1) ? 0.2 : -0.2) + " " + std::to_string((k & 2) ? y1 : y0) +
           " " + std::to_string((k & 4) ? 0.2 : -0.2) + "\n";
    }
    const int b = 8 * half + 1;
    const int f[12][3] = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                          {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
    for (const auto& t : f) {
      s += "f " + std::to_string(b + t[0]) + " " + std::to_string(b + t[1]) + " " +
           std::to_string(b + t[2]) + "\n";
    }
  }
  return s;
}

}  // namespace

TEST_CASE("fclass scan writes an organized labelled Kinect PCD, the same for the same seed") {
  const std::string mesh = writeText("box.obj", boxObj());
  const std::string a = tempDir() + "/a.pcd", b = tempDir() + "/b.pcd", c = tempDir() + "/c.pcd";
  const auto r = fclass::test::runFclass("scan " + mesh + " --out " + a + " --labels --seed 5");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("wrote " + a + ": 640x480,") == 0);
  CHECK(r.out.find("labels: 0=part0 1=part1 2=floor (-1 = no return)") != std::string::npos);
  const std::string bytes = fclass::test::readFile(a);
  CHECK(bytes.find("FIELDS x y z label") != std::string::npos);
  CHECK(bytes.find("WIDTH 640\nHEIGHT 480\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 307200") !=
        std::string::npos);
  REQUIRE(
      fclass::test::runFclass("scan " + mesh + " --out " + b + " --labels --seed 5").exit_code ==
      0);
  CHECK(fclass::test::readFile(b) == bytes);
  REQUIRE(
      fclass::test::runFclass("scan " + mesh + " --out " + c + " --labels --seed 6").exit_code ==
      0);
  CHECK(fclass::test::readFile(c) != bytes);
}

TEST_CASE("fclass scan with the laser sensor, a distance and sensor overrides") {
  const std::string mesh = writeText("box2.obj", boxObj());
  const std::string out = tempDir() + "/laser.pcd";
  const auto r = fclass::test::runFclass("scan " + mesh + " --out " + out +
                                         " --sensor laser --distance 1.5 --azimuth 10 "
                                         "--elevation 20 --sensor-field width=100 "
                                         "--sensor-field height=80");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find(": 100x80,") != std::string::npos);
  CHECK(r.out.find("sensor laser, distance 1.5 m") != std::string::npos);
  CHECK(fclass::test::readFile(out).find("FIELDS x y z\n") != std::string::npos);
}

TEST_CASE("bad meshes and options exit 2 with one clear line on stderr") {
  const std::string out = tempDir() + "/bad.pcd";
  const std::string missing = tempDir() + "/missing.obj";
  const std::string empty = writeText("empty.obj", "# no faces\nv 0 0 0\n");
  const std::string nan = writeText("nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
  const std::string fin = writeText(
      "fin.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 2 5\n");
  const std::string huge = writeText(
      "huge.obj", "v 0 0 0\nv 1e9 0 0\nv 0 1e9 0\nv 0 0 1e9\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  const std::string box = writeText("box3.obj", boxObj());
  const std::vector<std::pair<std::string, std::string>> cases = {
      {missing, "fclass: " + missing + ": mesh file not found\n"},
      {empty, "fclass: " + empty + ": "},
      {nan, "fclass: " + nan + ": vertex 2 has a non-finite coordinate (nan, "},
      {fin, "fclass: " + fin + ": non-manifold mesh: edge (0, 1) is shared by 3 triangles\n"},
      {huge, "fclass: " + huge +
                 ": absurd mesh size: largest extent 1e+09 m exceeds 100 m (wrong units?)\n"},
      {box + " --sensor sonar", "fclass: unknown sensor 'sonar' (known: kinect, laser)\n"},
      {box + " --elevation 120", "fclass: scan setup: elevation_deg = 120 must be in [-89, 89]"},
      {box + " --sensor-field dropout_rate=2",
       "fclass: scan setup: sensor.dropout_rate = 2 must be in [0, 1)\n"},
      {box + " --sensor-field colour=red", "fclass: unknown sensor field 'colour' (known: "},
      {box + " --distance 1 --fit 0.5", "fclass: --distance excludes --fit"},
      {box + " --mesh-units ft", "fclass: --mesh-units: 'ft' is not m, cm or mm\n"},
  };
  for (const auto& [args, message] : cases) {
    INFO(args);
    const auto r = fclass::test::runFclass("scan " + args + " --out " + out);
    CHECK(r.exit_code == 2);
    CHECK(r.err.rfind(message, 0) == 0);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
  // Allowed on request.
  CHECK(fclass::test::runFclass("scan " + fin + " --allow-non-manifold --out " + out).exit_code ==
        0);
  // A missing output directory is bad input too.
  const auto r = fclass::test::runFclass("scan " + box + " --out /nonexistent_fclass/x.pcd");
  CHECK(r.exit_code == 2);
  CHECK(r.err ==
        "fclass: /nonexistent_fclass/x.pcd: cannot write PCD file: directory "
        "/nonexistent_fclass does not exist\n");
}

// End-to-end tests of `fclass synth`.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/cli/run_fclass.h"

namespace {

std::string freshDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "fclass_test_cli_synth" / name;
  std::filesystem::remove_all(dir);
  return dir.string();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

const std::string kRecipes = std::string(FCLASS_SOURCE_DIR) + "/tools/recipes/";

}  // namespace

TEST_CASE("fclass synth writes scans, manifest.csv and a contact sheet") {
  const std::string out = freshDir("ok");
  const std::string sheet = out + "_sheet.png";
  const auto r =
      fclass::test::runFclass("synth " + kRecipes + "airplane_no_vertical_stabilizer.yaml " +
                              kRecipes + "mug_handle_blocked.yaml --out " + out +
                              " --count 2 --seed 3 --clutter 2 --quiet "
                              "--contact-sheet " +
                              sheet);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("wrote 4 scans from 2 recipes and " + out + "/manifest.csv and " + sheet) == 0);
  const auto rows = lines(fclass::test::readFile(out + "/manifest.csv"));
  REQUIRE(rows.size() == 5);
  CHECK(rows[0] == "file,category,expected,handle_visible,units,up,source,notes");
  CHECK(rows[1].rfind("airplane_no_vertical_stabilizer_000.pcd,airplane_no_vertical_stabilizer,"
                      "none,na,m,ground,fclass-synth:airplane_no_vertical_stabilizer.yaml,\"seed=",
                      0) == 0);
  CHECK(rows[3].rfind("mug_handle_blocked_000.pcd,mug_handle_blocked,none,", 0) == 0);
  CHECK(rows[3].find("clutter=2") != std::string::npos);
  for (const char* f : {"airplane_no_vertical_stabilizer_001.pcd", "mug_handle_blocked_001.pcd"}) {
    CHECK(std::filesystem::file_size(out + "/" + f) > 10000);
  }
  const std::string png = fclass::test::readFile(sheet);
  REQUIRE(png.size() > 1000);
  CHECK(png.substr(1, 3) == "PNG");
}

TEST_CASE("fclass synth is reproducible for a seed") {
  const std::string a = freshDir("a"), b = freshDir("b");
  const std::string recipe = kRecipes + "plate.yaml";
  REQUIRE(
      fclass::test::runFclass("synth " + recipe + " --out " + a + " --count 1 --quiet").exit_code ==
      0);
  REQUIRE(
      fclass::test::runFclass("synth " + recipe + " --out " + b + " --count 1 --quiet").exit_code ==
      0);
  CHECK(fclass::test::readFile(a + "/plate_000.pcd") ==
        fclass::test::readFile(b + "/plate_000.pcd"));
  CHECK(fclass::test::readFile(a + "/manifest.csv") == fclass::test::readFile(b + "/manifest.csv"));
}

TEST_CASE("fclass synth rejects bad recipes and options with exit 2") {
  const auto dir = std::filesystem::temp_directory_path() / "fclass_test_cli_synth";
  std::filesystem::create_directories(dir);
  const std::string bad = (dir / "bad.yaml").string();
  std::ofstream(bad) << "format_version: 1\ngenerator: legged_platform\ncategory: chair\n"
                        "expected: chair\nparams:\n  legz: 4\n";
  const auto r = fclass::test::runFclass("synth " + bad + " --out " + freshDir("bad"));
  CHECK(r.exit_code == 2);
  CHECK(r.err.rfind("fclass: " + bad + ":6:3: params.legz: unknown parameter of legged_platform",
                    0) == 0);
  const auto missing = fclass::test::runFclass("synth /nonexistent.yaml --out " + freshDir("m"));
  CHECK(missing.exit_code == 2);
  CHECK(missing.err == "fclass: /nonexistent.yaml: recipe not found\n");
  const auto count =
      fclass::test::runFclass("synth " + kRecipes + "plate.yaml --count 0 --out " + freshDir("c"));
  CHECK(count.exit_code == 2);
  CHECK(count.err == "fclass: count = 0 must be in [1, 100000]\n");
}

// End-to-end tests of `fclass batch` on a manifest written by `fclass synth`.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/cli/run_fclass.h"

namespace fs = std::filesystem;
using fclass::test::runFclass;

TEST_CASE("fclass batch prints accuracy and a confusion matrix, writes JSON lines") {
  const fs::path d =
      fs::temp_directory_path() / ("fclass_test_cli_batch_" + std::to_string(::getpid()));
  fs::remove_all(d);
  const std::string recipes = std::string(FCLASS_SOURCE_DIR) + "/tools/recipes/";
  REQUIRE(runFclass("synth " + recipes + "mug_cylindrical.yaml " + recipes +
                    "glass_no_aperture.yaml --out " + d.string() + " --count 1 --seed 7 --quiet")
              .exit_code == 0);
  const std::string manifest = (d / "manifest.csv").string();
  const auto one = runFclass("batch " + manifest + " --out " + (d / "r1.jsonl").string() +
                             " --summary-json " + (d / "s.json").string());
  const auto two = runFclass("batch " + manifest + " --jobs 2 --out " + (d / "r2.jsonl").string());
  REQUIRE(one.exit_code == 0);
  REQUIRE(two.exit_code == 0);
  CHECK(one.out == two.out);  // the same result whatever the number of jobs
  CHECK(fclass::test::readFile((d / "r1.jsonl").string()) ==
        fclass::test::readFile((d / "r2.jsonl").string()));
  CHECK(one.out.rfind("accuracy: ", 0) == 0);
  CHECK(one.out.find("confusion (rows: expected, columns: classification)") != std::string::npos);
  CHECK(one.err.find("[2/2] ") != std::string::npos);

  std::istringstream lines(fclass::test::readFile((d / "r1.jsonl").string()));
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    const auto j = nlohmann::json::parse(line);
    CHECK(j.contains("expected"));
    CHECK(j["classes"].size() == 11);
    CHECK(j["correct"] == (j["classification"] == j["expected"]));
    ++n;
  }
  CHECK(n == 2);
  const auto s = nlohmann::json::parse(fclass::test::readFile((d / "s.json").string()));
  CHECK(s["scans"] == 2);
  CHECK(s["confusion"].is_object());
}

TEST_CASE("fclass batch: a missing manifest or column is exit 2, an unreadable scan an error row") {
  CHECK(runFclass("batch /nonexistent/manifest.csv").exit_code == 2);
  const fs::path d =
      fs::temp_directory_path() / ("fclass_test_cli_batch_bad_" + std::to_string(::getpid()));
  fs::create_directories(d);
  std::ofstream(d / "m.csv") << "file,expected\nmissing.pcd,mug\n";
  const auto r =
      runFclass("batch " + (d / "m.csv").string() + " --out " + (d / "r.jsonl").string());
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.rfind("accuracy: 0 / 1 = 0.0%  (1 unreadable)", 0) == 0);
  const auto j = nlohmann::json::parse(fclass::test::readFile((d / "r.jsonl").string()));
  CHECK(j["classification"] == "error");
  CHECK(j["error"].get<std::string>().find("missing.pcd") != std::string::npos);
}

TEST_CASE("fclass batch --stride reads every scan at that stride") {
  // A Kinect frame of a mug (PCL's test data): a mug at stride 2, a glass at stride 3,
  // where its handle is too thin to be found (as `fclass classify --stride` says).
  const fs::path d =
      fs::temp_directory_path() / ("fclass_test_cli_batch_stride_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  const fs::path mug =
      fs::weakly_canonical(fs::path(FCLASS_SOURCE_DIR) / "../shared/data/real/pcl/tsm_mug.pcd");
  const std::string manifest = (d / "manifest.csv").string();
  std::ofstream(manifest) << "file,expected\n" << fs::relative(mug, d).string() << ",mug\n";
  const auto two = runFclass("batch " + manifest + " --stride 2");
  const auto three = runFclass("batch " + manifest + " --stride 3");
  REQUIRE(two.exit_code == 0);
  REQUIRE(three.exit_code == 0);
  CHECK(two.out.rfind("accuracy: 1 / 1 = 100.0%", 0) == 0);
  CHECK(three.out.rfind("accuracy: 0 / 1 = 0.0%", 0) == 0);
  CHECK(runFclass("batch " + manifest + " --stride 17").exit_code == 2);
  fs::remove_all(d);
}

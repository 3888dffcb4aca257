// End-to-end tests of `fclass classify` on scans made by fclass's own scanner.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/cli/run_fclass.h"

namespace fs = std::filesystem;
using fclass::test::runFclass;

namespace {

/// A folder with one seeded scan per recipe, made once per test process.
const std::string& corpus() {
  static const std::string dir = [] {
    const fs::path d =
        fs::temp_directory_path() / ("fclass_test_cli_classify_" + std::to_string(::getpid()));
    fs::remove_all(d);
    const std::string recipes = std::string(FCLASS_SOURCE_DIR) + "/tools/recipes/";
    const auto r =
        runFclass("synth " + recipes + "chair_four_legs.yaml " + recipes + "mug_cylindrical.yaml " +
                  recipes + "sofa_blob.yaml --out " + d.string() + " --count 1 --seed 7 --quiet");
    REQUIRE(r.exit_code == 0);
    return d.string();
  }();
  return dir;
}

}  // namespace

TEST_CASE("classify --json follows the contract and is reproducible byte for byte") {
  const std::string scan = corpus() + "/chair_four_legs_000.pcd";
  const auto a = runFclass("classify " + scan + " --json --no-timing");
  const auto b = runFclass("classify " + scan + " --json --no-timing");
  REQUIRE(a.exit_code == 0);
  CHECK(a.out == b.out);
  const auto j = nlohmann::json::parse(a.out);
  CHECK(j["scan"] == scan);
  CHECK(j.contains("classification"));
  REQUIRE(j["classes"].size() == 15);
  for (const auto& c : j["classes"]) {
    CHECK(
        (c["verdict"] == "accepted" || c["verdict"] == "rejected" || c["verdict"] == "undecided"));
    if (c["verdict"] != "accepted") CHECK(!c["reason"].get<std::string>().empty());
  }
  CHECK(j["classes"][0]["class"] == "airplane");  // class-name order
  // a class's variant is its own entry, after the main description, and names itself
  CHECK(j["classes"][3]["class"] == "chair");
  CHECK_FALSE(j["classes"][3].contains("variant"));
  CHECK(j["classes"][4]["class"] == "chair");
  CHECK(j["classes"][4]["variant"] == "bench");
  CHECK(j["classes"][5]["class"] == "chair");
  CHECK(j["classes"][5]["variant"] == "sofa");
  CHECK(j["classes"][5]["verdict"] == "rejected");
  CHECK(j["classification"] == "chair");
  CHECK_FALSE(j.contains("variant"));  // the one-person seat was accepted
  CHECK(j["primitives"].size() > 0);
  CHECK(j["search"]["expansions"].get<int>() >= 11);
  CHECK_FALSE(j.contains("timing_ms"));
  const auto t = nlohmann::json::parse(runFclass("classify " + scan + " --json").out);
  CHECK(t["timing_ms"].contains("segment"));
}

TEST_CASE("a seat for several people with a back is a chair, and says which description held") {
  const std::string scan = corpus() + "/sofa_blob_000.pcd";
  const auto r = runFclass("classify " + scan + " --json --no-timing");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["classification"] == "chair");
  CHECK(j["variant"] == "sofa");
  REQUIRE(j["classes"][5]["variant"] == "sofa");
  CHECK(j["classes"][5]["verdict"] == "accepted");
  CHECK(j["grade"] == j["classes"][5]["grade"]);
  // its seat is longer than one sitter's: the one-person description rejects it
  CHECK(j["classes"][3]["verdict"] == "rejected");
  CHECK(j["classes"][3]["reason"].get<std::string>().rfind("seat: no hypothesis", 0) == 0);
  const auto text = runFclass("classify " + scan + " --no-timing");
  CHECK(text.out.find("\nclassification: chair (sofa) (grade ") != std::string::npos);
  CHECK(text.out.find("\nchair/sofa   accepted ") != std::string::npos);
  // --only names a class (every description) or one description
  const auto one = runFclass("classify " + scan + " --json --no-timing --only chair/sofa");
  REQUIRE(one.exit_code == 0);
  CHECK(nlohmann::json::parse(one.out)["classes"].size() == 1);
  const auto all = runFclass("classify " + scan + " --json --no-timing --only chair");
  CHECK(nlohmann::json::parse(all.out)["classes"].size() == 3);
}

TEST_CASE("classify --only verifies the named classes, and --trace writes the trees") {
  const std::string scan = corpus() + "/mug_cylindrical_000.pcd";
  const std::string trace = corpus() + "/trace.json";
  const auto r =
      runFclass("classify " + scan + " --json --no-timing --only mug,glass --trace " + trace);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["classes"].size() == 2);
  CHECK(j["classes"][0]["class"] == "glass");
  CHECK(j["classes"][1]["class"] == "mug");
  const auto t = nlohmann::json::parse(fclass::test::readFile(trace));
  CHECK(t.contains("mug"));
  CHECK(t["mug"].contains("steps"));
  const auto dot = runFclass("classify " + scan + " --only mug --trace " + corpus() + "/t.dot");
  CHECK(dot.exit_code == 0);
  CHECK(fclass::test::readFile(corpus() + "/t.dot").rfind("digraph verification {", 0) == 0);
}

TEST_CASE("classify --interleave --index: same classification, less work, byte for byte again") {
  const std::string scan = corpus() + "/mug_cylindrical_000.pcd";
  const std::string t1 = corpus() + "/il1.json", t2 = corpus() + "/il2.json";
  const auto seq = runFclass("classify " + scan + " --json --no-timing");
  const auto a =
      runFclass("classify " + scan + " --json --no-timing --interleave --index --trace " + t1);
  const auto b =
      runFclass("classify " + scan + " --json --no-timing --interleave --index --trace " + t2);
  REQUIRE(a.exit_code == 0);
  CHECK(a.out == b.out);
  CHECK(fclass::test::readFile(t1) == fclass::test::readFile(t2));
  const auto js = nlohmann::json::parse(seq.out), ji = nlohmann::json::parse(a.out);
  CHECK(ji["classification"] == "mug");
  CHECK(js["classification"] == "mug");
  CHECK(js["search"]["expansions"] == 18);
  CHECK(ji["search"]["expansions"] == 14);
  // the glass is a container without a handle: it cannot outrank an accepted mug
  CHECK(ji["classes"][6]["class"] == "glass");
  CHECK(ji["classes"][6]["verdict"] == "undecided");
  CHECK(ji["classes"][6]["reason"] ==
        "interleaving stopped it after 0 expansions: mug is accepted with 2 functional parts and "
        "0 whole-object tests, at least as much as this class can explain with 1 functional part "
        "and 1 whole-object test");
}

TEST_CASE("classify reports bad input on one line with exit 2") {
  const auto missing = runFclass("classify /nonexistent/scan.pcd");
  CHECK(missing.exit_code == 2);
  CHECK(missing.err.find("/nonexistent/scan.pcd") != std::string::npos);
  CHECK(std::count(missing.err.begin(), missing.err.end(), '\n') == 1);

  const auto unknown = runFclass("classify " + corpus() + "/mug_cylindrical_000.pcd --only sofa");
  CHECK(unknown.exit_code == 2);
  CHECK(unknown.err.rfind("fclass: unknown class 'sofa'; known classes: airplane, bag, bed,", 0) ==
        0);

  const auto order = runFclass("classify " + corpus() + "/mug_cylindrical_000.pcd --order random");
  CHECK(order.exit_code == 2);

  const auto budget = runFclass("classify " + corpus() +
                                "/mug_cylindrical_000.pcd --json --no-timing --max-expansions 1");
  REQUIRE(budget.exit_code == 0);
  // One expansion decides nothing that needs a search: the classes with candidates for
  // their first part run out of budget, the others are rejected without one.
  const auto verdicts = nlohmann::json::parse(budget.out);
  REQUIRE(verdicts["classes"].size() == 15);
  int undecided = 0;
  for (const auto& c : verdicts["classes"]) {
    INFO(c["class"].get<std::string>());
    CHECK(c["verdict"] != "accepted");
    if (c["verdict"] == "undecided") {
      ++undecided;
      CHECK(c["reason"] == "search budget of 1 expansions exhausted");
    } else {
      CHECK(c["reason"].get<std::string>().find(": no hypothesis") != std::string::npos);
    }
    if (c["class"] == "mug") CHECK(c["verdict"] == "undecided");
  }
  CHECK(undecided >= 1);
}

TEST_CASE("classify reads the classes from --classes: a class is a YAML file") {
  const fs::path dir = fs::path(corpus()) / "classes";
  fs::create_directories(dir);
  fs::copy_file(std::string(FCLASS_SOURCE_DIR) + "/classes.d/glass.yaml", dir / "glass.yaml",
                fs::copy_options::overwrite_existing);
  const auto r = runFclass("classify " + corpus() + "/mug_cylindrical_000.pcd --json --no-timing " +
                           "--classes " + dir.string());
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["classes"].size() == 1);
  CHECK(j["classes"][0]["class"] == "glass");
}

TEST_CASE("a mug whose handle is blocked is no glass either: the handle is no part of a glass") {
  const fs::path d =
      fs::temp_directory_path() / ("fclass_test_cli_blocked_mug_" + std::to_string(::getpid()));
  fs::remove_all(d);
  REQUIRE(runFclass("synth " + std::string(FCLASS_SOURCE_DIR) +
                    "/tools/recipes/mug_handle_blocked.yaml --out " + d.string() +
                    " --count 3 --seed 1 --quiet")
              .exit_code == 0);
  for (const std::string scan : {"mug_handle_blocked_001.pcd", "mug_handle_blocked_002.pcd"}) {
    INFO(scan);
    const auto r = runFclass("classify " + (d / scan).string() + " --json --no-timing");
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["classification"].is_null());  // none of the known classes
    for (const auto& c : j["classes"]) {
      if (c["class"] != "glass") continue;
      CHECK(c["verdict"] == "rejected");
      CHECK(c["reason"].get<std::string>().rfind(
                "whole-object test explains_object failed: the found parts hold ", 0) == 0);
    }
  }
  fs::remove_all(d);
}

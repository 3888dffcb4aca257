// The verdicts do not depend on the search order (issue: "one verdict whatever the
// order"): every scan of the dev sets and of the synthesized corpus is classified with
// both orderings and the classification and every class's verdict must agree.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/cli/run_fclass.h"

namespace fs = std::filesystem;
using fclass::test::runFclass;

namespace {

/// Per scan file: its classification and "class=verdict" of every class, in class order.
std::map<std::string, std::string> verdictsOf(const std::string& jsonl, int* undecided) {
  std::map<std::string, std::string> out;
  std::istringstream in(fclass::test::readFile(jsonl));
  std::string line;
  while (std::getline(in, line)) {
    const nlohmann::json j = nlohmann::json::parse(line);
    std::string v = j.value("classification", std::string("(error)")) + ":";
    for (const auto& c : j.value("classes", nlohmann::json::array())) {
      v += " " + c["class"].get<std::string>() + "=" + c["verdict"].get<std::string>();
      if (c["verdict"] == "undecided") ++*undecided;
    }
    out[j["file"].get<std::string>()] = v;
  }
  return out;
}

/// Runs the manifest with both orderings in `dir`; returns the number of scans compared.
size_t checkBothOrders(const std::string& manifest, const fs::path& dir) {
  fs::create_directories(dir);
  const std::string p = (dir / "probabilistic.jsonl").string();
  const std::string a = (dir / "arbitrary.jsonl").string();
  REQUIRE(runFclass("batch " + manifest + " --no-timing --jobs 2 --order probabilistic --out " + p)
              .exit_code == 0);
  REQUIRE(runFclass("batch " + manifest + " --no-timing --jobs 2 --order arbitrary --out " + a)
              .exit_code == 0);
  int undecided_p = 0, undecided_a = 0;
  const auto vp = verdictsOf(p, &undecided_p);
  const auto va = verdictsOf(a, &undecided_a);
  REQUIRE(vp.size() == va.size());
  size_t compared = 0;
  for (const auto& [file, verdicts] : vp) {
    // A verdict cut short by the search budget may differ; the test counts those.
    if (verdicts.find("=undecided") != std::string::npos ||
        va.at(file).find("=undecided") != std::string::npos)
      continue;
    INFO(file);
    CHECK(verdicts == va.at(file));
    ++compared;
  }
  WARN(manifest << ": " << compared << " scans compared, undecided verdicts " << undecided_p
                << " (probabilistic) and " << undecided_a << " (arbitrary)");
  return compared;
}

fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() /
         ("fclass_test_search_order_" + name + "_" + std::to_string(::getpid()));
}

std::string devSet(const std::string& name) {
  return (fs::path(FCLASS_SOURCE_DIR) / "../shared/data" / name / "manifest.csv").string();
}

}  // namespace

TEST_CASE("both search orders give the same verdicts on the real scans") {
  const fs::path d = scratch("real");
  CHECK(checkBothOrders(devSet("real"), d) == 70);
  fs::remove_all(d);
}

TEST_CASE("both search orders give the same verdicts on the renders seen from 1-2 m") {
  const fs::path d = scratch("cad");
  CHECK(checkBothOrders(devSet("cad"), d) == 50);
  fs::remove_all(d);
}

TEST_CASE("both search orders give the same verdicts on the renders seen from 3-3.5 m") {
  const fs::path d = scratch("cad2");
  CHECK(checkBothOrders(devSet("cad2"), d) == 262);
  fs::remove_all(d);
}

TEST_CASE("both search orders give the same verdicts on the synthesized corpus") {
  const fs::path d = scratch("corpus");
  REQUIRE(runFclass("synth " + std::string(FCLASS_SOURCE_DIR) + "/tools/recipes --out " +
                    d.string() + " --count 10 --seed 1 --quiet")
              .exit_code == 0);
  CHECK(checkBothOrders((d / "manifest.csv").string(), d / "runs") == 220);
  fs::remove_all(d);
}

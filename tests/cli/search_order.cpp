// The verdicts do not depend on the search order (issue: "one verdict whatever the
// order"): every scan of the dev sets and of the synthesized corpus is classified with
// both orderings and the classification and every class's verdict must agree. The same
// scans classified with interleaved classes and the class index must get the same
// classification, with the verdicts of every class searched to the end unchanged, the
// classes the index skips rejected by the full search too, and no more work.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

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

std::vector<nlohmann::json> linesOf(const std::string& jsonl) {
  std::vector<nlohmann::json> out;
  std::istringstream in(fclass::test::readFile(jsonl));
  std::string line;
  while (std::getline(in, line)) out.push_back(nlohmann::json::parse(line));
  return out;
}

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

/// Compares the interleaved, indexed run `il` with the sequential run `seq` of the same
/// scans, line by line (the batch writes rows in manifest order).
void checkInterleaved(const std::string& seq, const std::string& il) {
  const auto a = linesOf(seq), b = linesOf(il);
  REQUIRE(a.size() == b.size());
  size_t expansions_seq = 0, expansions_il = 0, skipped = 0, stopped = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    INFO(a[i]["file"]);
    CHECK(a[i]["classification"] == b[i]["classification"]);
    const size_t es = a[i]["search"]["expansions"], ei = b[i]["search"]["expansions"];
    CHECK(ei <= es);
    expansions_seq += es;
    expansions_il += ei;
    const auto& ca = a[i]["classes"];
    const auto& cb = b[i]["classes"];
    REQUIRE(ca.size() == cb.size());
    for (size_t k = 0; k < ca.size(); ++k) {
      INFO(ca[k]["class"]);
      const std::string reason = cb[k].value("reason", std::string());
      if (startsWith(reason, "skipped by the class index:")) {
        CHECK(ca[k]["verdict"] == "rejected");
        ++skipped;
      } else if (startsWith(reason, "interleaving stopped it")) {
        CHECK(cb[k]["verdict"] == "undecided");
        ++stopped;
      } else {
        CHECK(ca[k]["verdict"] == cb[k]["verdict"]);
        CHECK(ca[k].value("reason", std::string()) == reason);
        CHECK(ca[k]["grade"] == cb[k]["grade"]);
      }
    }
  }
  WARN(seq << ": expansions " << expansions_seq << " one class after another, " << expansions_il
           << " interleaved with the index; " << skipped << " class verdicts skipped by the index, "
           << stopped << " stopped");
}

/// Runs the manifest with both orderings, and interleaved with the class index, in `dir`;
/// returns the number of scans whose orderings were compared.
size_t checkBothOrders(const std::string& manifest, const fs::path& dir) {
  fs::create_directories(dir);
  const std::string p = (dir / "probabilistic.jsonl").string();
  const std::string a = (dir / "arbitrary.jsonl").string();
  const std::string il = (dir / "interleaved.jsonl").string();
  REQUIRE(runFclass("batch " + manifest + " --no-timing --jobs 2 --order probabilistic --out " + p)
              .exit_code == 0);
  REQUIRE(runFclass("batch " + manifest + " --no-timing --jobs 2 --order arbitrary --out " + a)
              .exit_code == 0);
  REQUIRE(runFclass("batch " + manifest + " --no-timing --jobs 2 --interleave --index --out " + il)
              .exit_code == 0);
  checkInterleaved(p, il);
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

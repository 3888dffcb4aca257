// End-to-end tests of `fclass batch` on a manifest written by `fclass synth`.
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <vector>

#include "tests/cli/html_document.h"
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
  const auto one =
      runFclass("batch " + manifest + " --no-timing --out " + (d / "r1.jsonl").string() +
                " --summary-json " + (d / "s.json").string());
  const auto two =
      runFclass("batch " + manifest + " --no-timing --jobs 2 --out " + (d / "r2.jsonl").string());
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
    // 11 classes; chair has three descriptions, table and plate two
    CHECK(j["classes"].size() == 15);
    CHECK(j["correct"] == (j["classification"] == j["expected"]));
    ++n;
  }
  CHECK(n == 2);
  const auto s = nlohmann::json::parse(fclass::test::readFile((d / "s.json").string()));
  CHECK(s["scans"] == 2);
  CHECK(s["confusion"].is_object());
  CHECK(s["recognizer_work"]["container"]["calls"].get<int>() >= 2);

  // --recognizer-work: the estimates beside what the calls returned, times when timed
  const auto work = runFclass("batch " + manifest + " --recognizer-work");
  REQUIRE(work.exit_code == 0);
  CHECK(work.out.find("\nrecognizer work (per call: n_h estimated / returned / accepted; W_r "
                      "estimated; measured time)\nrecognizer             calls   n_h est  "
                      "returned  accepted      W_r   ms/call     ms/hyp ms/hyp/W_r\n") !=
        std::string::npos);
  CHECK(work.out.find("\ncontainer ") != std::string::npos);
  CHECK(work.out.find("        -          -          -\n") == std::string::npos);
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

namespace {

/// A fresh folder under the temporary directory, named for the test and the process.
fs::path freshFolder(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("fclass_test_cli_batch_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// A manifest of three real scans and one missing file in `d`, reaching the shared data
/// through the link `d/data` so that its `file` column is the same wherever the
/// repository and the data are: a mug read as a mug, a mug read as a glass, a box and a
/// scan that is not there.
std::string writeRealManifest(const fs::path& d) {
  fs::create_directory_symlink(fs::path(FCLASS_SOURCE_DIR) / "../shared/data/real", d / "data");
  const std::string manifest = (d / "manifest.csv").string();
  std::ofstream(manifest) << "file,category,expected,units,up\n"
                             "data/pcl/tsm_mug.pcd,mug,mug,m,ground\n"
                             "data/mosd/learn33_o5.pcd,mug,mug,m,ground\n"
                             "data/mosd/learn0_o3.pcd,box,none,m,ground\n"
                             "data/missing.pcd,mug,mug,m,ground\n";
  return manifest;
}

std::vector<nlohmann::json> readLines(const fs::path& file) {
  std::istringstream in(fclass::test::readFile(file.string()));
  std::vector<nlohmann::json> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

/// Checks that `page` is well formed, self-contained and that its links resolve: to
/// files beside it, or to ids in it. Returns the parsed page.
fclass::test::HtmlDocument checkPage(const fs::path& page) {
  INFO(page.string());
  REQUIRE(fs::exists(page));
  const auto doc = fclass::test::parseHtml(fclass::test::readFile(page.string()));
  INFO(doc.problem);
  CHECK(doc.well_formed);
  const std::set<std::string> ids(doc.ids.begin(), doc.ids.end());
  CHECK(ids.size() == doc.ids.size());  // ids are unique
  for (const std::string& link : doc.links) {
    INFO(link);
    CHECK(link.find("://") == std::string::npos);  // no network
    if (link.rfind("#", 0) == 0) {
      CHECK(ids.count(link.substr(1)) == 1);
    } else {
      CHECK(fs::exists(page.parent_path() / link.substr(0, link.find('#'))));
    }
  }
  return doc;
}

}  // namespace

TEST_CASE("fclass batch --report writes a well-formed page whose links resolve and counts agree") {
  const fs::path d = freshFolder("report");
  const std::string manifest = writeRealManifest(d);
  const auto r = runFclass("batch " + manifest + " --no-timing --jobs 2 --report " +
                           (d / "report").string() + " --summary-json " + (d / "s.json").string() +
                           " --out " + (d / "r.jsonl").string());
  REQUIRE(r.exit_code == 0);
  const auto summary = nlohmann::json::parse(fclass::test::readFile((d / "s.json").string()));
  const auto index = checkPage(d / "report/index.html");
  // Every scan of the manifest has a row, and a page that is well formed too.
  CHECK(index.elements_of_class.at("scan") == 4);
  for (const nlohmann::json& line : readLines(d / "r.jsonl")) {
    const std::string row = "scan-" + std::to_string(line["row"].get<int>());
    CHECK(std::count(index.ids.begin(), index.ids.end(), row) == 1);
  }
  int pages = 0;
  for (const std::string& link : index.links)
    if (link.rfind("scans/", 0) == 0 && link.size() > 5 &&
        link.substr(link.size() - 5) == ".html") {
      checkPage(d / "report" / link);
      ++pages;
    }
  CHECK(pages >= 4);
  // The counts on the page are those of the summary.
  CHECK(index.id_text.at("count-scans") == std::to_string(summary["scans"].get<int>()));
  CHECK(index.id_text.at("count-correct") == std::to_string(summary["correct"].get<int>()));
  CHECK(index.id_text.at("count-unreadable") == "1");
  CHECK(summary["unreadable"] == 1);
  for (const char* group : {"per_class", "per_category"}) {
    std::string prefix = group;
    prefix[3] = '-';
    for (const auto& [name, counts] : summary[group].items()) {
      CHECK(index.id_text.at(prefix + "-" + name + "-correct") ==
            std::to_string(counts["correct"].get<int>()));
      CHECK(index.id_text.at(prefix + "-" + name + "-scans") ==
            std::to_string(counts["scans"].get<int>()));
    }
  }
  CHECK(summary["per_class"]["mug"]["scans"] == 3);
  CHECK(summary["per_category"]["box"]["scans"] == 1);
  // The missing scan is a row marked unreadable with the reason; the others ran.
  const std::string html = fclass::test::readFile((d / "report/index.html").string());
  CHECK(html.find("unreadable: ") != std::string::npos);
  CHECK(html.find("missing.pcd") != std::string::npos);
  CHECK(summary["scans"] == 4);
  fs::remove_all(d);
}

TEST_CASE("fclass batch --report into a folder that cannot be made is one line and exit 2") {
  const fs::path d = freshFolder("report_bad");
  const std::string manifest = writeRealManifest(d);
  const auto r = runFclass("batch " + manifest + " --report /dev/null/report");
  CHECK(r.exit_code == 2);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(r.err.find("/dev/null/report") != std::string::npos);
  CHECK(r.err.find("[1/") == std::string::npos);  // no scan ran
  fs::remove_all(d);
}

TEST_CASE(
    "fclass batch JSON lines carry timing and search counters, the summary their median and "
    "maximum") {
  const fs::path d = freshFolder("timing");
  std::ofstream(d / "m.csv") << "file,expected\n"
                             << fs::relative(
                                    fs::weakly_canonical(fs::path(FCLASS_SOURCE_DIR) /
                                                         "../shared/data/real/pcl/tsm_mug.pcd"),
                                    d)
                                    .string()
                             << ",mug\n";
  const auto r = runFclass("batch " + (d / "m.csv").string() + " --out " +
                           (d / "r.jsonl").string() + " --summary-json " + (d / "s.json").string());
  REQUIRE(r.exit_code == 0);
  const auto line = readLines(d / "r.jsonl").at(0);
  for (const char* stage : {"load", "segment", "classify", "total"})
    CHECK(line["timing_ms"][stage].get<double>() >= 0);
  for (const char* counter : {"expansions", "recognizer_calls", "hypotheses"})
    CHECK(line["search"][counter].get<int>() > 0);
  const auto s = nlohmann::json::parse(fclass::test::readFile((d / "s.json").string()));
  CHECK(s["search"]["expansions"]["median"] == line["search"]["expansions"]);
  CHECK(s["search"]["hypotheses"]["max"] == line["search"]["hypotheses"]);
  for (const char* stage : {"load", "segment", "classify"}) {
    CHECK(s["timing_ms"][stage].contains("median"));
    CHECK(s["timing_ms"][stage].contains("max"));
  }
  fs::remove_all(d);
}

namespace {

/// A hand-made JSON line of `fclass batch --out`.
std::string handMadeLine(int row, const std::string& file, const std::string& expected,
                         const std::string& got) {
  return nlohmann::json({{"row", row},
                         {"file", file},
                         {"expected", expected},
                         {"classification", got},
                         {"correct", expected == got},
                         {"classes", nlohmann::json::array()}})
             .dump() +
         "\n";
}

}  // namespace

TEST_CASE("fclass batch-merge --compare lists the fixed and broken scans, broken first") {
  const fs::path d = freshFolder("compare");
  std::ofstream(d / "old.jsonl") << handMadeLine(0, "a.pcd", "mug", "mug")
                                 << handMadeLine(1, "b.pcd", "mug", "glass")
                                 << handMadeLine(2, "c.pcd", "glass", "glass")
                                 << handMadeLine(3, "d.pcd", "none", "mug");
  std::ofstream(d / "new.jsonl") << handMadeLine(0, "a.pcd", "mug", "mug")
                                 << handMadeLine(1, "b.pcd", "mug", "mug")
                                 << handMadeLine(2, "c.pcd", "glass", "mug")
                                 << handMadeLine(3, "d.pcd", "none", "glass")
                                 << handMadeLine(4, "e.pcd", "none", "none");
  const auto r = runFclass("batch-merge " + (d / "new.jsonl").string() + " --compare " +
                           (d / "old.jsonl").string() + " --report " + (d / "report").string());
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find(": 1 fixed, 1 broken, 2 unchanged, 1 new\n") != std::string::npos);
  CHECK(r.out.find("broken: c.pcd (now mug)\nfixed: b.pcd (now mug)\n") != std::string::npos);
  const auto index = checkPage(d / "report/index.html");
  CHECK(index.id_text.at("count-fixed") == "1");
  CHECK(index.id_text.at("count-broken") == "1");
  CHECK(index.id_text.at("count-unchanged") == "2");
  CHECK(index.id_text.at("list-broken").find("c.pcd") != std::string::npos);
  CHECK(index.id_text.at("list-broken").find("b.pcd") == std::string::npos);
  CHECK(index.id_text.at("list-fixed").find("b.pcd") != std::string::npos);
  CHECK(index.id_text.at("list-fixed").find("c.pcd") == std::string::npos);
  // The scan rows: broken first, then fixed, then the rest in manifest order.
  std::vector<std::string> rows;
  for (const std::string& id : index.ids)
    if (id.rfind("scan-", 0) == 0) rows.push_back(id);
  CHECK(rows == std::vector<std::string>{"scan-2", "scan-1", "scan-0", "scan-3", "scan-4"});
  fs::remove_all(d);
}

TEST_CASE("fclass batch shards 1/3, 2/3, 3/3 merged equal the unsharded run byte for byte") {
  const fs::path d = freshFolder("shards");
  const std::string manifest = writeRealManifest(d);
  const std::string whole = d.string() + "/whole";
  REQUIRE(runFclass("batch " + manifest + " --no-timing --out " + whole + ".jsonl --summary-json " +
                    whole + ".json --report " + whole)
              .exit_code == 0);
  std::string shards;
  for (int i = 1; i <= 3; ++i) {
    const std::string part = d.string() + "/part" + std::to_string(i);
    const auto r = runFclass("batch " + manifest + " --no-timing --shard " + std::to_string(i) +
                             "/3 --out " + part + ".jsonl --report " + d.string() + "/merged");
    REQUIRE(r.exit_code == 0);
    CHECK(r.err.find(i == 1 ? "[2/2] " : "[1/1] ") != std::string::npos);
    shards += " " + part + ".jsonl";
  }
  const std::string merged = d.string() + "/merged";
  const auto m = runFclass("batch-merge" + shards + " --manifest " + manifest + " --out " + merged +
                           ".jsonl --summary-json " + merged + ".json --report " + merged);
  REQUIRE(m.exit_code == 0);
  CHECK(fclass::test::readFile(merged + ".jsonl") == fclass::test::readFile(whole + ".jsonl"));
  CHECK(fclass::test::readFile(merged + ".json") == fclass::test::readFile(whole + ".json"));
  CHECK(fclass::test::readFile(merged + "/index.html") ==
        fclass::test::readFile(whole + "/index.html"));
  checkPage(merged + "/index.html");
  // A shard out of range, a row in two shards and a row in none are bad input.
  CHECK(runFclass("batch " + manifest + " --shard 4/3").exit_code == 2);
  CHECK(runFclass("batch " + manifest + " --shard 0/3").exit_code == 2);
  CHECK(runFclass("batch-merge" + shards + " " + d.string() + "/part1.jsonl").exit_code == 2);
  CHECK(runFclass("batch-merge " + d.string() + "/part1.jsonl --manifest " + manifest).exit_code ==
        2);
  fs::remove_all(d);
}

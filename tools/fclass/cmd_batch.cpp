// `fclass batch MANIFEST.csv [--out RESULTS.jsonl] [--summary-json FILE] [--jobs N] [--stride N]
// [--classes DIR] [--patterns DIR] [--only C,…] [--order …] [--no-whole-object-test]`:
// classifies every scan of a manifest (columns file, expected, units, up; `file`
// relative to the manifest), shows progress on stderr, prints the accuracy and a
// confusion matrix. A scan that cannot be read counts as an error, not a crash.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>

#include "engine/core/error.h"
#include "engine/io/manifest_reader.h"
#include "tools/fclass/classify_pipeline.h"
#include "tools/fclass/commands.h"
#include "tools/fclass/stride_option.h"
#include "tools/fclass/verification_args.h"

namespace fclass::cli {
namespace {

struct BatchArgs {
  std::string manifest;
  std::string out, summary_json;
  int jobs = 1;
  int stride = 1;
  VerificationArgs verification;
};

struct RowResult {
  std::string file, expected, predicted, error;
  nlohmann::json classes = nlohmann::json::array();
};

double round6(double v) { return std::round(v * 1e6) / 1e6; }

RowResult runRow(const ManifestRow& row, const Manifest& m, const ModelLibrary& library,
                 const PipelineOptions& base) {
  RowResult r;
  r.file = row.get("file");
  r.expected = row.get("expected", "none");
  PipelineOptions o = base;
  o.units = row.get("units", "m");
  o.up = row.get("up", "ground");
  try {
    const PipelineResult p = classifyFile(m.folder + "/" + r.file, library, o);
    r.predicted = p.classification.best.empty() ? "none" : p.classification.best;
    for (const ClassResult& c : p.classification.classes) {
      nlohmann::json cj = {
          {"class", c.class_name}, {"verdict", verdictName(c.verdict)}, {"grade", round6(c.grade)}};
      if (c.verdict != Verdict::kAccepted) cj["reason"] = c.reason;
      r.classes.push_back(cj);
    }
  } catch (const InputError& e) {
    r.predicted = "error";
    r.error = e.diagnostics().empty() ? e.what() : e.diagnostics().front().str();
  }
  return r;
}

void runBatch(const BatchArgs& a) {
  if (a.jobs < 1) throw InputError("--jobs is " + std::to_string(a.jobs) + "; it must be >= 1");
  const Manifest m = readManifest(a.manifest, {"file", "expected"});
  const ModelLibrary library = a.verification.loadLibrary();
  PipelineOptions base;
  base.stride = a.stride;
  a.verification.applyTo(base);

  std::vector<RowResult> results(m.rows.size());
  std::atomic<size_t> next{0}, done{0};
  std::mutex progress;
  auto worker = [&] {
    for (size_t i = next++; i < m.rows.size(); i = next++) {
      results[i] = runRow(m.rows[i], m, library, base);
      const RowResult& r = results[i];
      std::lock_guard<std::mutex> lock(progress);
      std::fprintf(stderr, "[%zu/%zu] %s: %s (expected %s)%s\n", ++done, m.rows.size(),
                   r.file.c_str(), r.predicted.c_str(), r.expected.c_str(),
                   r.predicted == r.expected ? "" : "  <- wrong");
    }
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < std::min<int>(a.jobs, static_cast<int>(m.rows.size())); ++k)
    pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();

  // Results in manifest order, whatever the number of jobs.
  std::set<std::string> labels;
  std::map<std::pair<std::string, std::string>, int> confusion;
  int correct = 0, errors = 0;
  std::ofstream jsonl;
  if (!a.out.empty()) {
    jsonl.open(a.out, std::ios::binary);
    if (!jsonl) throw InputError(SourceLocation{a.out, 0, 0}, "cannot write");
  }
  for (const RowResult& r : results) {
    labels.insert(r.expected);
    labels.insert(r.predicted);
    ++confusion[{r.expected, r.predicted}];
    correct += r.predicted == r.expected ? 1 : 0;
    errors += r.predicted == "error" ? 1 : 0;
    if (jsonl.is_open()) {
      nlohmann::json j = {{"file", r.file},
                          {"expected", r.expected},
                          {"classification", r.predicted},
                          {"correct", r.predicted == r.expected},
                          {"classes", r.classes}};
      if (!r.error.empty()) j["error"] = r.error;
      jsonl << j.dump() << "\n";
    }
  }
  const size_t n = results.size();
  std::printf("accuracy: %d / %zu = %.1f%%  (%d unreadable)\n", correct, n,
              n ? 100.0 * correct / n : 0.0, errors);
  std::printf("\nconfusion (rows: expected, columns: classification)\n%-12s", "");
  for (const std::string& l : labels) std::printf(" %8.8s", l.c_str());
  std::printf("\n");
  for (const std::string& e : labels) {
    bool any = false;
    for (const std::string& p : labels) any = any || confusion.count({e, p});
    if (!any) continue;
    std::printf("%-12.12s", e.c_str());
    for (const std::string& p : labels) {
      auto it = confusion.find({e, p});
      std::printf(" %8d", it == confusion.end() ? 0 : it->second);
    }
    std::printf("\n");
  }
  if (!a.summary_json.empty()) {
    nlohmann::json s = {{"manifest", a.manifest},
                        {"scans", n},
                        {"correct", correct},
                        {"unreadable", errors},
                        {"accuracy", n ? round6(double(correct) / n) : 0.0}};
    nlohmann::json cm = nlohmann::json::object();
    for (const auto& [key, count] : confusion) cm[key.first][key.second] = count;
    s["confusion"] = cm;
    std::ofstream f(a.summary_json, std::ios::binary);
    f << s.dump(2) << "\n";
    if (!f) throw InputError(SourceLocation{a.summary_json, 0, 0}, "cannot write");
  }
}

}  // namespace

void addBatchCommand(CLI::App& app) {
  auto args = std::make_shared<BatchArgs>();
  CLI::App* cmd =
      app.add_subcommand("batch", "classify every scan of a manifest.csv; accuracy and confusion");
  cmd->add_option("MANIFEST", args->manifest, "manifest.csv (columns file, expected, units, up)")
      ->required();
  cmd->add_option("--out", args->out, "write one JSON line per scan");
  cmd->add_option("--summary-json", args->summary_json, "write accuracy and confusion as JSON");
  cmd->add_option("--jobs", args->jobs, "scans classified in parallel (default 1)");
  addStrideOption(*cmd, args->stride);
  args->verification.addTo(*cmd);
  cmd->callback([args] { runBatch(*args); });
}

}  // namespace fclass::cli

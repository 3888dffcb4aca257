// `fclass batch MANIFEST.csv [--out RESULTS.jsonl] [--summary-json FILE] [--report DIR]
// [--compare OLD.jsonl] [--shard I/N] [--jobs N] [--no-timing] [--stride N]
// [--classes DIR] [--patterns DIR] [--only C,…] [--order …] [--no-whole-object-test]`:
// classifies every scan of a manifest (columns file, expected, units, up; `file`
// relative to the manifest), shows progress on stderr, prints the accuracy and a
// confusion matrix. A scan that cannot be read counts as an error, not a crash.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>

#include "engine/core/error.h"
#include "engine/io/manifest_reader.h"
#include "engine/report/classification_json.h"
#include "tools/fclass/batch_outputs.h"
#include "tools/fclass/batch_shard.h"
#include "tools/fclass/classify_pipeline.h"
#include "tools/fclass/commands.h"
#include "tools/fclass/stride_option.h"
#include "tools/fclass/verification_args.h"

namespace fclass::cli {
namespace {

struct BatchArgs {
  std::string manifest;
  BatchOutputArgs outputs;
  std::string shard = "1/1";
  int jobs = 1;
  int stride = 1;
  bool no_timing = false;
  VerificationArgs verification;
};

double round1(double v) { return std::round(v * 10) / 10; }

/// The JSON line of one classified scan (without "row", "file", "expected"…).
void describeResult(const PipelineResult& p, bool timing, nlohmann::json& line) {
  const Classification& c = p.classification;
  line["classification"] = c.best.empty() ? "none" : c.best;
  if (!c.best_variant.empty()) line["variant"] = c.best_variant;
  nlohmann::json classes = nlohmann::json::array();
  for (const ClassResult& r : c.classes) {
    nlohmann::json cj = {{"class", r.class_name}};
    if (!r.variant.empty()) cj["variant"] = r.variant;
    cj["verdict"] = verdictName(r.verdict);
    cj["grade"] = roundForJson(r.grade);
    if (r.verdict == Verdict::kAccepted) cj["parts"] = assignedPartsToJson(r, &p.segmented);
    if (r.verdict != Verdict::kAccepted) cj["reason"] = r.reason;
    classes.push_back(cj);
  }
  line["classes"] = classes;
  line["primitive_parts"] = p.segmented.parts.size();
  line["search"] = {{"expansions", c.stats.expansions},
                    {"recognizer_calls", c.stats.recognizer_calls},
                    {"hypotheses", c.stats.hypotheses}};
  nlohmann::json work = nlohmann::json::object();
  for (const auto& [id, w] : c.stats.recognizers) {
    nlohmann::json e = {{"calls", w.calls},
                        {"estimated_hypotheses", roundForJson(w.estimated_hypotheses)},
                        {"hypotheses", w.hypotheses},
                        {"accepted", w.accepted},
                        {"estimated_work", roundForJson(w.estimated_work)}};
    if (timing) e["propose_ms"] = roundForJson(1000 * w.seconds);
    work[id] = e;
  }
  line["recognizer_work"] = work;
  if (timing)
    line["timing_ms"] = {{"load", round1(p.read_ms)},
                         {"segment", round1(p.segment_ms)},
                         {"classify", round1(p.classify_ms)},
                         {"total", round1(p.read_ms + p.segment_ms + p.classify_ms)}};
}

/// Classifies manifest row `index` and, with a report, writes its files.
nlohmann::json runRow(size_t index, const Manifest& m, const ModelLibrary& library,
                      const PipelineOptions& base, bool timing, const BatchReportWriter* report) {
  const ManifestRow& row = m.rows[index];
  nlohmann::json line = {{"row", index},
                         {"file", row.get("file")},
                         {"expected", row.get("expected", "none")},
                         {"classes", nlohmann::json::array()}};
  const std::string category = row.get("category");
  if (!category.empty()) line["category"] = category;
  PipelineOptions o = base;
  o.units = row.get("units", "m");
  o.up = row.get("up", "ground");
  std::optional<PipelineResult> p;
  try {
    p = classifyFile(m.folder + "/" + row.get("file"), library, o);
    describeResult(*p, timing, line);
  } catch (const InputError& e) {
    line["classification"] = "error";
    line["error"] = e.diagnostics().empty() ? e.what() : e.diagnostics().front().str();
  }
  line["correct"] = line["classification"] == line["expected"];
  if (report) {
    nlohmann::json full;
    if (p) {
      full = classificationToJson(p->classification, p->segmented);
      if (timing) full["timing_ms"] = line["timing_ms"];
    }
    report->writeScan(line, p ? &*p : nullptr, full);
  }
  return line;
}

void runBatch(const BatchArgs& a) {
  if (a.jobs < 1) throw InputError("--jobs is " + std::to_string(a.jobs) + "; it must be >= 1");
  const BatchShard shard = parseBatchShard(a.shard);
  const Manifest m = readManifest(a.manifest, {"file", "expected"});
  const std::vector<nlohmann::json> compared_run = readComparedRun(a.outputs);
  const ModelLibrary library = a.verification.loadLibrary();
  PipelineOptions base;
  base.stride = a.stride;
  a.verification.applyTo(base);

  std::unique_ptr<BatchReportWriter> report;
  if (!a.outputs.report.empty()) {
    std::vector<std::string> files;
    for (const ManifestRow& row : m.rows) files.push_back(row.get("file"));
    const std::string index = shard.whole() ? "index.html"
                                            : "index-shard-" + std::to_string(shard.index) +
                                                  "-of-" + std::to_string(shard.count) + ".html";
    report = std::make_unique<BatchReportWriter>(a.outputs.report, files, index);
  }

  std::vector<size_t> rows;
  for (size_t i = 0; i < m.rows.size(); ++i)
    if (shard.contains(i)) rows.push_back(i);
  std::vector<nlohmann::json> lines(rows.size());
  std::atomic<size_t> next{0}, done{0};
  std::mutex progress;
  std::exception_ptr failure;
  auto worker = [&] {
    for (size_t k = next++; k < rows.size(); k = next++) {
      try {
        lines[k] = runRow(rows[k], m, library, base, !a.no_timing, report.get());
      } catch (...) {
        std::lock_guard<std::mutex> lock(progress);
        if (!failure) failure = std::current_exception();
        next = rows.size();
        return;
      }
      const nlohmann::json& l = lines[k];
      const std::string got = l["classification"], expected = l["expected"];
      std::lock_guard<std::mutex> lock(progress);
      std::fprintf(stderr, "[%zu/%zu] %s: %s (expected %s)%s\n", ++done, rows.size(),
                   l["file"].get<std::string>().c_str(), got.c_str(), expected.c_str(),
                   got == expected ? "" : "  <- wrong");
    }
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < std::min<int>(a.jobs, static_cast<int>(rows.size())); ++k)
    pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);

  // Results in manifest order, whatever the number of jobs.
  writeBatchOutputs(lines, a.outputs, compared_run, a.manifest, shard.whole() ? "" : shard.str(),
                    report.get());
}

}  // namespace

void addBatchCommand(CLI::App& app) {
  auto args = std::make_shared<BatchArgs>();
  CLI::App* cmd =
      app.add_subcommand("batch", "classify every scan of a manifest.csv; accuracy and confusion");
  cmd->add_option("MANIFEST", args->manifest, "manifest.csv (columns file, expected, units, up)")
      ->required();
  args->outputs.addTo(*cmd);
  cmd->add_option("--shard", args->shard,
                  "run only every N-th row starting at row I (I/N, 1-based; join the shards "
                  "with fclass batch-merge)");
  cmd->add_option("--jobs", args->jobs, "scans classified in parallel (default 1)");
  cmd->add_flag("--no-timing", args->no_timing,
                "leave out timings, so that the outputs are byte-for-byte reproducible");
  addStrideOption(*cmd, args->stride);
  args->verification.addTo(*cmd);
  cmd->callback([args] { runBatch(*args); });
}

}  // namespace fclass::cli

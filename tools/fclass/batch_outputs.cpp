#include "tools/fclass/batch_outputs.h"

#include <cstdio>
#include <fstream>

#include "engine/core/error.h"
#include "engine/report/batch_summary.h"
#include "engine/report/recognizer_work_table.h"
#include "engine/report/run_comparison.h"
#include "tools/fclass/json_lines.h"

namespace fclass::cli {

void BatchOutputArgs::addTo(CLI::App& cmd) {
  cmd.add_option("--out", out, "write one JSON line per scan");
  cmd.add_option("--summary-json", summary_json,
                 "write accuracy, confusion, per-class and per-category accuracy, median and "
                 "maximum work and time as JSON");
  cmd.add_option("--report", report,
                 "write an HTML report into this folder (index.html and a page per scan)");
  cmd.add_option("--compare", compare,
                 "mark what changed against an earlier run's --out file (fixed, broken)");
  cmd.add_flag("--recognizer-work", recognizer_work,
               "print, per recognizer, the hypothesis counts and work the search estimated "
               "(n_h, W_r) beside what its calls returned and cost");
}

std::vector<nlohmann::json> readComparedRun(const BatchOutputArgs& args) {
  return args.compare.empty() ? std::vector<nlohmann::json>{} : readJsonLines(args.compare);
}

void writeBatchOutputs(const std::vector<nlohmann::json>& lines, const BatchOutputArgs& args,
                       const std::vector<nlohmann::json>& compared_run, const std::string& manifest,
                       const std::string& shard, const BatchReportWriter* report) {
  if (!args.out.empty()) {
    std::ofstream f(args.out, std::ios::binary);
    for (const nlohmann::json& l : lines) f << l.dump() << "\n";
    if (!f) throw InputError(SourceLocation{args.out, 0, 0}, "cannot write");
  }
  nlohmann::json summary = summarizeBatch(lines);
  if (!manifest.empty()) summary["manifest"] = manifest;
  if (!shard.empty()) summary["shard"] = shard;
  std::fputs(batchSummaryText(summary).c_str(), stdout);
  if (args.recognizer_work) std::fputs(recognizerWorkText(summary).c_str(), stdout);

  RunComparison comparison;
  BatchReportComparison compared;
  if (!args.compare.empty()) {
    comparison = compareRuns(compared_run, lines);
    compared = {&comparison, args.compare.substr(args.compare.find_last_of('/') + 1)};
    std::printf("\ncompared with %s: %d fixed, %d broken, %d unchanged, %d new\n",
                args.compare.c_str(), comparison.fixed, comparison.broken, comparison.unchanged,
                comparison.added);
    for (RunChange change : {RunChange::kBroken, RunChange::kFixed})
      for (const nlohmann::json& l : lines) {
        const auto it = comparison.by_file.find(l.value("file", ""));
        if (it != comparison.by_file.end() && it->second == change)
          std::printf("%s: %s (now %s)\n", runChangeName(change), l.value("file", "").c_str(),
                      l.value("classification", "").c_str());
      }
  }
  if (!args.summary_json.empty()) {
    std::ofstream f(args.summary_json, std::ios::binary);
    f << summary.dump(2) << "\n";
    if (!f) throw InputError(SourceLocation{args.summary_json, 0, 0}, "cannot write");
  }
  if (report) report->writeIndex(lines, summary, compared);
}

}  // namespace fclass::cli

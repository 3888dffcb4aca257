// What `fclass batch` and `fclass batch-merge` make of a run's JSON lines: the JSON
// lines file, the summary (printed, and as JSON), the comparison with an earlier run
// and the report's index page. One implementation, so that merged shards and a whole
// run give the same bytes.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/fclass/batch_report_writer.h"

namespace fclass::cli {

struct BatchOutputArgs {
  std::string out;               ///< --out: the JSON lines, in manifest order
  std::string summary_json;      ///< --summary-json
  std::string report;            ///< --report DIR
  std::string compare;           ///< --compare OLD.jsonl
  bool recognizer_work = false;  ///< --recognizer-work: print recognizerWorkText

  /// Registers --out, --summary-json, --report, --compare and --recognizer-work on `cmd`.
  void addTo(CLI::App& cmd);
};

/// The earlier run's lines (empty when no --compare). Throws InputError.
std::vector<nlohmann::json> readComparedRun(const BatchOutputArgs& args);

/// Writes --out and --summary-json, prints the summary text and the comparison on
/// stdout, and writes the report's index with `report` (may be null). `manifest` and
/// `shard` ("I/N", empty for a whole run) go into the summary.
void writeBatchOutputs(const std::vector<nlohmann::json>& lines, const BatchOutputArgs& args,
                       const std::vector<nlohmann::json>& compared_run, const std::string& manifest,
                       const std::string& shard, const BatchReportWriter* report);

}  // namespace fclass::cli

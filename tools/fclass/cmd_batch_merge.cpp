// `fclass batch-merge A.jsonl B.jsonl … [--manifest MANIFEST.csv] [--out RESULTS.jsonl]
// [--summary-json FILE] [--report DIR] [--compare OLD.jsonl]`: joins the JSON lines of
// the shards of one manifest (`fclass batch --shard I/N --out …`) into one run, in
// manifest order: the same lines, summary and report as one unsharded run.
#include <algorithm>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/io/manifest_reader.h"
#include "tools/fclass/batch_outputs.h"
#include "tools/fclass/commands.h"
#include "tools/fclass/json_lines.h"

namespace fclass::cli {
namespace {

struct BatchMergeArgs {
  std::vector<std::string> shards;
  std::string manifest;
  BatchOutputArgs outputs;
};

/// The lines of every shard, by manifest row; InputError for a line without a row or
/// a row that two lines claim.
std::vector<nlohmann::json> joinShards(const std::vector<std::string>& shard_files) {
  std::map<size_t, std::pair<nlohmann::json, std::string>> by_row;
  for (const std::string& file : shard_files)
    for (nlohmann::json& line : readJsonLines(file)) {
      if (!line.contains("row") || !line["row"].is_number_unsigned())
        throw InputError(SourceLocation{file, 0, 0},
                         "line of " + line.value("file", "") +
                             " has no \"row\" (written by an fclass batch without shards?)");
      const size_t row = line["row"].get<size_t>();
      const auto [it, inserted] = by_row.try_emplace(row, line, file);
      if (!inserted)
        throw InputError(SourceLocation{file, 0, 0}, "manifest row " + std::to_string(row) + " (" +
                                                         line.value("file", "") + ") is also in " +
                                                         it->second.second);
    }
  std::vector<nlohmann::json> lines;
  for (auto& entry : by_row) lines.push_back(std::move(entry.second.first));
  return lines;
}

void runBatchMerge(const BatchMergeArgs& a) {
  std::vector<nlohmann::json> lines = joinShards(a.shards);
  const std::vector<nlohmann::json> compared_run = readComparedRun(a.outputs);
  // The `file` column of every row, for the report's page names: from the manifest when
  // given (which must then be covered entirely), else from the lines themselves.
  std::vector<std::string> files;
  if (!a.manifest.empty()) {
    const Manifest m = readManifest(a.manifest, {"file", "expected"});
    for (const ManifestRow& row : m.rows) files.push_back(row.get("file"));
    std::vector<bool> seen(files.size(), false);
    for (const nlohmann::json& l : lines) {
      const size_t row = l["row"].get<size_t>();
      if (row >= files.size() || l.value("file", "") != files[row])
        throw InputError(SourceLocation{a.manifest, 0, 0},
                         "row " + std::to_string(row) + " of the shards (" + l.value("file", "") +
                             ") is not that row of this manifest");
      seen[row] = true;
    }
    const auto missing = std::find(seen.begin(), seen.end(), false);
    if (missing != seen.end())
      throw InputError(SourceLocation{a.manifest, 0, 0},
                       std::to_string(std::count(seen.begin(), seen.end(), false)) +
                           " rows are in no shard, the first " +
                           files[static_cast<size_t>(missing - seen.begin())]);
  } else {
    for (const nlohmann::json& l : lines) {
      const size_t row = l["row"].get<size_t>();
      if (files.size() <= row) files.resize(row + 1);
      files[row] = l.value("file", "");
    }
  }
  std::unique_ptr<BatchReportWriter> report;
  if (!a.outputs.report.empty())
    report = std::make_unique<BatchReportWriter>(a.outputs.report, files, "index.html");
  writeBatchOutputs(lines, a.outputs, compared_run, a.manifest, "", report.get());
}

}  // namespace

void addBatchMergeCommand(CLI::App& app) {
  auto args = std::make_shared<BatchMergeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "batch-merge", "join the --out files of fclass batch --shard runs into one summary/report");
  cmd->add_option("SHARDS", args->shards, "the shards' JSON lines files (fclass batch --out)")
      ->required();
  cmd->add_option("--manifest", args->manifest,
                  "the manifest the shards ran on: checks every row is there once and names "
                  "it in the summary (as fclass batch does)");
  args->outputs.addTo(*cmd);
  cmd->callback([args] { runBatchMerge(*args); });
}

}  // namespace fclass::cli

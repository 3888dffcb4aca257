// Writes the folder of a batch report (`--report DIR`): DIR/scans/NAME.{html, png,
// thumb.png, json, trace.json[, trace.dot, trace.svg]} per scan, as each scan is done,
// and the index page at the end. NAME comes from the manifest's `file` column
// (scanPageNames), so every shard of a manifest names a scan's files alike.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/report/batch_report_html.h"
#include "tools/fclass/classify_pipeline.h"

namespace fclass::cli {

class BatchReportWriter {
 public:
  /// `manifest_files`: the `file` column of every manifest row, in order. `index_file`:
  /// the index page's name in `dir`. Creates `dir` and `dir/scans`; throws InputError
  /// (one line) when they cannot be created or written.
  BatchReportWriter(std::string dir, const std::vector<std::string>& manifest_files,
                    std::string index_file);

  /// Writes the files of the scan of `line` (its "row" names it): with `result`, its
  /// pictures, JSON (`classification_json`) and verification trees; without (an
  /// unreadable scan), a page with the reason. Safe to call from several threads for
  /// different rows. Throws InputError when a file cannot be written.
  void writeScan(const nlohmann::json& line, const PipelineResult* result,
                 const nlohmann::json& classification_json) const;

  /// Writes the index page of `lines`; a row links to its page and thumbnail when they
  /// exist in the folder (written by this run or by the shards of a merge).
  void writeIndex(const std::vector<nlohmann::json>& lines, const nlohmann::json& summary,
                  const BatchReportComparison& compared) const;

 private:
  std::string nameOf(const nlohmann::json& line) const;

  std::string dir_;
  std::vector<std::string> names_;  ///< per manifest row
  std::string index_file_;
};

}  // namespace fclass::cli

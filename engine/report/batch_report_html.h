// The HTML pages of a batch report (`fclass batch --report DIR`): one index page for
// the whole run and one page per scan. Self-contained: inline style and script, no
// network, pictures by relative links, so the folder works from file://.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/report/run_comparison.h"

namespace fclass {

/// One scan's row of the index page.
struct BatchReportRow {
  const nlohmann::json* line = nullptr;  ///< its JSON line (`fclass batch --out`)
  std::string page;                      ///< its page, relative to the index page; empty: none
  std::string thumbnail;                 ///< its small segmentation picture, relative; empty: none
};

/// Earlier run to mark changes against (`--compare`).
struct BatchReportComparison {
  const RunComparison* comparison = nullptr;  ///< null: no comparison
  std::string earlier;                        ///< what was compared against (file name)
};

/// The index page: counts (elements with ids "count-scans", "count-correct",
/// "count-unreadable", and with a comparison "count-fixed", "count-broken",
/// "count-unchanged", "count-new"), accuracy per expected class and per category (cells
/// "per-class-NAME-correct", "per-class-NAME-scans", "per-category-…"), the
/// confusion matrix whose cells link to lists of their scans ("cell-EXPECTED-GOT"),
/// median and maximum work and time, and one row per scan ("scan-ROW"), filterable by
/// "wrong only" and by class. With a comparison, broken scans are listed first, then
/// fixed ones, then the rest, each group in manifest order. `summary` is
/// summarizeBatch of the rows' lines.
std::string batchIndexHtml(const std::vector<BatchReportRow>& rows, const nlohmann::json& summary,
                           const BatchReportComparison& compared = {});

/// What one scan's page shows.
struct ScanPageContent {
  const nlohmann::json* line = nullptr;  ///< its JSON line
  std::string index;                     ///< the index page, relative to this page
  std::string picture;                   ///< full-size segmentation picture, relative; empty: none
  std::string trace_svg;        ///< verification trees drawn by Graphviz, relative; empty: none
  std::string trace_tree;       ///< the verification trees as indented text (traceToTree)
  std::string trace_json_file;  ///< the trees as JSON (`--trace`), relative; empty: none
  std::string json;             ///< the classification JSON (`classify --json`) text
  std::string json_file;        ///< the same in a file, relative; empty: none
};

std::string scanPageHtml(const ScanPageContent& content);

/// Why the scan's line is not correct, in words: unreadable and why, the expected
/// class's verdict and reason, or which class was preferred to it. Empty when correct.
std::string missReason(const nlohmann::json& line);

}  // namespace fclass

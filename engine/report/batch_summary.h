// The summary of a batch run (`fclass batch --summary-json`, `fclass batch-merge`),
// computed from its JSON lines alone, so that a run and the merge of its shards give
// the same summary.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace fclass {

/// From the JSON lines of `fclass batch --out` (each with "expected", "classification",
/// "correct", optional "category" (default "uncategorized"), "error", "search" and "timing_ms"):
/// {"scans", "correct", "unreadable", "accuracy" (fraction, 1e-6), "confusion":
/// {expected: {classification: count}}, "per_class": {expected: {"scans", "correct",
/// "accuracy"}}, "per_category": {category: {…}}, "search": {counter: {"median",
/// "max"}} and, when the lines carry timings, "timing_ms": {stage: {"median", "max"}}
/// (ms) over the readable scans}. The caller adds "manifest".
nlohmann::json summarizeBatch(const std::vector<nlohmann::json>& lines);

/// The text `fclass batch` prints: the accuracy line, then the confusion matrix (rows:
/// expected, columns: classification).
std::string batchSummaryText(const nlohmann::json& summary);

}  // namespace fclass

// What changed between two batch runs over the same scans: the view for "did my change
// help" (`fclass batch --compare OLD.jsonl`).
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace fclass {

enum class RunChange {
  kFixed,      ///< wrong (or unreadable) before, correct now
  kBroken,     ///< correct before, wrong (or unreadable) now
  kUnchanged,  ///< as correct or as wrong as before
  kNew,        ///< not in the earlier run
};

/// "fixed", "broken", "unchanged" or "new".
const char* runChangeName(RunChange c);

struct RunComparison {
  /// By the lines' "file" (the manifest's `file` column as written).
  std::map<std::string, RunChange> by_file;
  int fixed = 0, broken = 0, unchanged = 0, added = 0;
};

/// Compares the JSON lines of two runs (`fclass batch --out`), matching scans by
/// "file" and judging each by its "correct" field.
RunComparison compareRuns(const std::vector<nlohmann::json>& earlier,
                          const std::vector<nlohmann::json>& now);

}  // namespace fclass

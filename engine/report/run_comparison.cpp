#include "engine/report/run_comparison.h"

namespace fclass {

const char* runChangeName(RunChange c) {
  switch (c) {
    case RunChange::kFixed:
      return "fixed";
    case RunChange::kBroken:
      return "broken";
    case RunChange::kUnchanged:
      return "unchanged";
    case RunChange::kNew:
      return "new";
  }
  return "?";
}

RunComparison compareRuns(const std::vector<nlohmann::json>& earlier,
                          const std::vector<nlohmann::json>& now) {
  std::map<std::string, bool> was_correct;
  for (const nlohmann::json& l : earlier)
    was_correct[l.value("file", "")] = l.value("correct", false);
  RunComparison out;
  for (const nlohmann::json& l : now) {
    const std::string file = l.value("file", "");
    const bool correct = l.value("correct", false);
    const auto before = was_correct.find(file);
    RunChange c = RunChange::kUnchanged;
    if (before == was_correct.end()) {
      c = RunChange::kNew;
      ++out.added;
    } else if (correct && !before->second) {
      c = RunChange::kFixed;
      ++out.fixed;
    } else if (!correct && before->second) {
      c = RunChange::kBroken;
      ++out.broken;
    } else {
      ++out.unchanged;
    }
    out.by_file[file] = c;
  }
  return out;
}

}  // namespace fclass

#include "engine/report/recognizer_work_table.h"

#include <algorithm>
#include <cstdio>

namespace fclass {

std::string recognizerWorkText(const nlohmann::json& summary) {
  std::string out =
      "\nrecognizer work (per call: n_h estimated / returned / accepted; W_r estimated; "
      "measured time)\n";
  char line[256];
  std::snprintf(line, sizeof line, "%-20s %7s %9s %9s %9s %8s %9s %10s %10s\n", "recognizer",
                "calls", "n_h est", "returned", "accepted", "W_r", "ms/call", "ms/hyp",
                "ms/hyp/W_r");
  out += line;
  if (!summary.contains("recognizer_work")) return out;
  for (const auto& [id, w] : summary["recognizer_work"].items()) {
    const double calls = w.value("calls", 0.0);
    if (calls <= 0) continue;
    const double returned = w.value("hypotheses", 0.0), w_r = w.value("estimated_work", 0.0);
    std::snprintf(line, sizeof line, "%-20.20s %7.0f %9.2f %9.2f %9.2f %8.2f", id.c_str(), calls,
                  w.value("estimated_hypotheses", 0.0) / calls, returned / calls,
                  w.value("accepted", 0.0) / calls, w_r / calls);
    out += line;
    if (w.contains("propose_ms")) {
      const double ms = w["propose_ms"].get<double>();
      const double per_hyp = ms / std::max(returned, 1.0);
      std::snprintf(line, sizeof line, " %9.3f %10.4f %10.4f\n", ms / calls, per_hyp,
                    w_r > 0 ? per_hyp / (w_r / calls) : 0.0);
    } else {
      std::snprintf(line, sizeof line, " %9s %10s %10s\n", "-", "-", "-");
    }
    out += line;
  }
  return out;
}

}  // namespace fclass

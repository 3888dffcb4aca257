#include "engine/report/trace_tree_text.h"

#include <cstdio>

namespace fclass {

std::string traceToTree(const Classification& c) {
  std::string out;
  char line[512];
  for (const ClassResult& r : c.classes) {
    std::snprintf(line, sizeof line, "%s: %s (grade %.2f)\n", r.class_name.c_str(),
                  verdictName(r.verdict), r.grade);
    out += line;
    for (const TraceStep& s : r.trace) {
      std::string primitives;
      for (int p : s.primitives) primitives += (primitives.empty() ? "" : ",") + std::to_string(p);
      std::snprintf(line, sizeof line, "%*s%s: %s [%s] grade %.2f  P+ %.3f  %s\n",
                    2 * (s.depth + 1), "", s.part.c_str(), s.pattern.c_str(), primitives.c_str(),
                    s.hypothesis_grade, s.posterior, s.outcome.c_str());
      out += line;
    }
    if (r.trace_truncated) out += "  (trace truncated)\n";
  }
  return out;
}

}  // namespace fclass

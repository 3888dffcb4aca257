#include "engine/report/trace_tree_text.h"

#include <cstdio>

namespace fclass {

std::string traceToTree(const Classification& c) {
  std::string out;
  char line[512];
  for (const ClassResult& r : c.classes) {
    std::snprintf(line, sizeof line, "%s: %s (grade %.2f)\n", r.id().c_str(),
                  verdictName(r.verdict), r.grade);
    out += line;
    for (const TraceStep& s : r.trace) {
      std::string primitives;
      for (int p : s.primitives) primitives += (primitives.empty() ? "" : ",") + std::to_string(p);
      const int indent = 2 * (s.depth + 1);
      if (s.pattern.empty() && s.primitives.empty()) {  // no hypothesis to show
        std::snprintf(line, sizeof line, "%*s%s: %s\n", indent, "", s.part.c_str(),
                      s.outcome.c_str());
      } else {
        std::snprintf(line, sizeof line, "%*s%s: %s [%s] grade %.2f  P+ %.3f  %s\n", indent, "",
                      s.part.c_str(), s.pattern.c_str(), primitives.c_str(), s.hypothesis_grade,
                      s.posterior, s.outcome.c_str());
      }
      out += line;
    }
    if (r.trace_truncated) out += "  (trace truncated)\n";
  }
  return out;
}

}  // namespace fclass

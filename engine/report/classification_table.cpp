#include "engine/report/classification_table.h"

#include <cstdio>

#include "engine/report/segmentation_png.h"

namespace fclass {

std::string classificationTable(const Classification& c, const SegmentedScan& seg) {
  std::string out;
  char buf[512];
  int sticks = 0, plates = 0;
  for (const PrimitivePart& p : seg.parts) (p.kind == PartKind::kStick ? sticks : plates)++;
  std::snprintf(buf, sizeof buf, "scan: %s  (%zu primitive parts: %d sticks, %d plates)\n",
                seg.source.c_str(), seg.parts.size(), sticks, plates);
  out += buf;
  if (c.best.empty()) {
    out += "classification: none of the known classes\n\n";
  } else {
    for (const ClassResult& r : c.classes)
      if (c.isBest(r)) {
        const std::string kind = c.best_variant.empty() ? "" : " (" + c.best_variant + ")";
        std::snprintf(buf, sizeof buf, "classification: %s%s (grade %.2f)\n\n", c.best.c_str(),
                      kind.c_str(), r.grade);
        out += buf;
      }
  }
  std::snprintf(buf, sizeof buf, "%-12s %-9s %5s %6s  %s\n", "class", "verdict", "grade", "P+",
                "functional parts / reason");
  out += buf;
  for (const ClassResult& r : c.classes) {
    std::string detail;
    if (r.verdict == Verdict::kAccepted) {
      for (const PartAssignment& a : r.parts) {
        if (!detail.empty()) detail += "  ";
        if (!a.found) {
          detail += a.part + "=(absent)";
          continue;
        }
        std::string prims;
        for (int p : a.hypothesis.primitives) {
          if (!prims.empty()) prims += ",";
          prims +=
              p < static_cast<int>(seg.parts.size()) ? partLabel(seg.parts[p]) : std::to_string(p);
        }
        std::snprintf(buf, sizeof buf, "%s=%s[%s %.2f]", a.part.c_str(), prims.c_str(),
                      a.hypothesis.pattern.c_str(), a.hypothesis.grade);
        detail += buf;
      }
    } else {
      detail = r.reason;
    }
    std::snprintf(buf, sizeof buf, "%-12s %-9s %5.2f %6.3f  ", r.id().c_str(),
                  verdictName(r.verdict), r.grade, r.posterior);
    out += buf + detail + "\n";
  }
  std::snprintf(buf, sizeof buf,
                "\nsearch: %zu expansions, %zu recognizer calls (%zu memoized), %zu hypotheses, "
                "%zu relation checks\n",
                c.stats.expansions, c.stats.recognizer_calls, c.stats.memo_hits, c.stats.hypotheses,
                c.stats.relation_checks);
  return out + buf;
}

}  // namespace fclass

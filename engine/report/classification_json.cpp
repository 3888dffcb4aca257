#include "engine/report/classification_json.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/report/segmentation_json.h"
#include "engine/report/segmentation_png.h"

namespace fclass {

namespace {

nlohmann::json statsToJson(const SearchStats& s) {
  return {{"expansions", s.expansions},
          {"recognizer_calls", s.recognizer_calls},
          {"memo_hits", s.memo_hits},
          {"hypotheses", s.hypotheses},
          {"relation_checks", s.relation_checks},
          {"whole_object_tests", s.whole_object_tests}};
}

}  // namespace

double roundForJson(double v) { return std::round(v * 1e6) / 1e6; }

nlohmann::json assignedPartsToJson(const ClassResult& r, const SegmentedScan* labels_from) {
  nlohmann::json parts = nlohmann::json::object();
  for (const PartAssignment& a : r.parts) {
    if (!a.found) {
      parts[a.part] = nullptr;
      continue;
    }
    parts[a.part] = {{"primitives", a.hypothesis.primitives},
                     {"pattern", a.hypothesis.pattern},
                     {"grade", roundForJson(a.hypothesis.grade)}};
    if (!labels_from) continue;
    nlohmann::json labels = nlohmann::json::array();
    for (int id : a.hypothesis.primitives)
      labels.push_back(id >= 0 && id < static_cast<int>(labels_from->parts.size())
                           ? partLabel(labels_from->parts[id])
                           : std::to_string(id));
    parts[a.part]["labels"] = labels;
  }
  return parts;
}

nlohmann::json classResultToJson(const ClassResult& r) {
  nlohmann::json j = {{"class", r.class_name}};
  if (!r.variant.empty()) j["variant"] = r.variant;
  j.update({{"verdict", verdictName(r.verdict)},
            {"grade", roundForJson(r.grade)},
            {"posterior", roundForJson(r.posterior)},
            {"threshold", roundForJson(r.threshold)}});
  j["parts"] = assignedPartsToJson(r);
  j["explored_order"] = r.explored_order;
  if (r.verdict != Verdict::kAccepted) j["reason"] = r.reason;
  j["search"] = statsToJson(r.stats);
  return j;
}

nlohmann::json classificationToJson(const Classification& c, const SegmentedScan& seg) {
  nlohmann::json j;
  j["scan"] = seg.source;
  j["classification"] = c.best.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.best);
  if (!c.best_variant.empty()) j["variant"] = c.best_variant;
  double grade = 0;
  nlohmann::json classes = nlohmann::json::array();
  for (const ClassResult& r : c.classes) {
    if (c.isBest(r)) grade = r.grade;
    classes.push_back(classResultToJson(r));
  }
  j["grade"] = roundForJson(grade);
  j["classes"] = classes;
  nlohmann::json primitives = nlohmann::json::array();
  for (const PrimitivePart& p : seg.parts)
    primitives.push_back(partToJson(
        p, p.id < static_cast<int>(seg.part_cluster.size()) ? seg.part_cluster[p.id] : 0));
  j["primitives"] = primitives;
  j["search"] = statsToJson(c.stats);
  return j;
}

nlohmann::json traceToJson(const Classification& c) {
  nlohmann::json j = nlohmann::json::object();
  for (const ClassResult& r : c.classes) {
    nlohmann::json steps = nlohmann::json::array();
    for (const TraceStep& s : r.trace)
      steps.push_back({{"depth", s.depth},
                       {"part", s.part},
                       {"pattern", s.pattern},
                       {"primitives", s.primitives},
                       {"grade", roundForJson(s.hypothesis_grade)},
                       {"posterior", roundForJson(s.posterior)},
                       {"utility", roundForJson(s.utility)},
                       {"outcome", s.outcome}});
    j[r.id()] = {
        {"verdict", verdictName(r.verdict)}, {"steps", steps}, {"truncated", r.trace_truncated}};
  }
  return j;
}

std::string traceToDot(const Classification& c) {
  std::string out = "digraph verification {\n  rankdir=LR;\n  node [shape=box, fontsize=10];\n";
  int node = 0;
  for (const ClassResult& r : c.classes) {
    const std::string root = "n" + std::to_string(node++);
    // DOT ids: letters, digits, _ — the node counter keeps "a/b" and "a_b" apart
    std::string cluster = r.id();
    std::replace(cluster.begin(), cluster.end(), '/', '_');
    cluster += "_" + std::to_string(node);
    out += "  subgraph cluster_" + cluster + " {\n    label=\"" + r.id() + ": " +
           verdictName(r.verdict) + "\";\n";
    out += "    " + root + " [label=\"" + r.id() + "\", shape=ellipse];\n";
    std::vector<std::string> stack = {root};  // parent at each depth
    for (const TraceStep& s : r.trace) {
      const std::string id = "n" + std::to_string(node++);
      char label[256];
      std::string prims;
      for (int p : s.primitives) prims += (prims.empty() ? "" : ",") + std::to_string(p);
      std::snprintf(label, sizeof label, "%s: %s [%s]\\ngrade %.2f  P+ %.3f\\n%s", s.part.c_str(),
                    s.pattern.c_str(), prims.c_str(), s.hypothesis_grade, s.posterior,
                    s.outcome.c_str());
      const size_t depth = static_cast<size_t>(s.depth);
      if (stack.size() > depth + 1) stack.resize(depth + 1);
      const std::string parent = stack.back();
      out += "    " + id + " [label=\"" + label + "\"];\n    " + parent + " -> " + id + ";\n";
      stack.push_back(id);
    }
    out += "  }\n";
  }
  return out + "}\n";
}

}  // namespace fclass

// `fclass hypotheses SCAN --class NAME [--json] [--verbose] [--classes DIR]
// [--patterns DIR] [--units m|cm|mm] [--up ground|X,Y,Z] [--stride N]`: for every functional part
// of one class, the hypotheses its recognizer proposes on the scan, best first (no search, no cues
// beyond the ground). For inspecting and tuning recognizers and class files (DESIGN.md, command
// line). --verbose adds the rejected hypotheses with their reasons.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/core/error.h"
#include "engine/io/scan_reader.h"
#include "engine/model/bundled_paths.h"
#include "engine/model/model_library.h"
#include "engine/parts/segment_scan.h"
#include "engine/recognizers/builtin_catalog.h"
#include "engine/recognizers/recognizer.h"
#include "tools/fclass/commands.h"
#include "tools/fclass/stride_option.h"

namespace fclass::cli {
namespace {

struct HypothesesArgs {
  std::string scan;
  std::string class_name;
  bool json = false;
  bool verbose = false;
  std::string classes_dir, patterns_dir;
  std::string units = "m";
  std::string up = "ground";
  int stride = 1;
};

double round3(double v) { return std::round(v * 1000) / 1000; }

nlohmann::json toJson(const Hypothesis& h, bool verbose) {
  nlohmann::json j;
  j["primitives"] = h.primitives;
  j["pattern"] = h.pattern;
  j["grade"] = round3(h.grade);
  if (verbose) {
    nlohmann::json m = nlohmann::json::object();
    for (const auto& [k, v] : h.measurements) m[k] = round3(v);
    j["measurements"] = m;
    if (!h.accepted()) j["rejection"] = h.rejection;
  }
  return j;
}

std::string ids(const std::vector<int>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + std::to_string(v[i]);
  return s;
}

void runHypotheses(const HypothesesArgs& a) {
  const Catalog& catalog = builtinCatalog();
  const ModelLibrary library =
      loadModelLibrary({a.classes_dir.empty() ? bundledClassesDir() : a.classes_dir,
                        a.patterns_dir.empty() ? bundledPatternsDir() : a.patterns_dir},
                       catalog);
  const ClassModel* model = library.findClass(a.class_name);
  if (!model) {
    std::vector<std::string> names;
    for (const ClassModel& c : library.classes) names.push_back(c.id());
    throw InputError("unknown class '" + a.class_name + "' (known: " + joinIds(names) + ")");
  }
  std::vector<Diagnostic> unbuilt = unimplementedComponents(*model, catalog);
  if (!unbuilt.empty()) throw InputError(std::move(unbuilt));

  ReadOptions ro;
  ro.units = a.units;
  ro.stride = a.stride;
  const Scan scan = readScan(a.scan, ro);
  SegmentOptions so;
  so.lowlevel.up = parseUpVector(a.up);
  const SegmentedScan seg = segmentScan(scan, so);
  const SpaceOracle space(scan, seg.sensor_to_object, so.oracle);

  nlohmann::json out;
  out["class"] = model->name;
  if (!model->variant.empty()) out["variant"] = model->variant;
  out["scan"] = a.scan;
  out["parts"] = nlohmann::json::object();
  std::string table;
  char line[256];
  for (const PartModel& part : model->parts) {
    const RecognizerImpl* impl = recognizerImpls().find(part.recognizer);
    if (!impl) throw std::logic_error("no implementation for recognizer " + part.recognizer);
    std::vector<const DesignPattern*> patterns;
    if (const DesignPatternSet* set = library.patternsFor(part.recognizer))
      patterns = selectPatterns(*set, part.design_patterns);
    const CueSet cues;
    const RecognizerCall call{seg, part.params, patterns, cues, &space};
    const std::vector<Hypothesis> hs = impl->propose(call);
    nlohmann::json list = nlohmann::json::array();
    int accepted = 0, rejected = 0;
    for (const Hypothesis& h : hs) (h.accepted() ? accepted : rejected)++;
    std::snprintf(line, sizeof line, "%s (%s): %d hypotheses, %d rejected, n_h estimate %.0f\n",
                  part.name.c_str(), part.recognizer.c_str(), accepted, rejected,
                  impl->estimateCount(call));
    table += line;
    for (const Hypothesis& h : hs) {
      if (!h.accepted() && !a.verbose) continue;
      list.push_back(toJson(h, a.verbose));
      std::snprintf(line, sizeof line, "  %-12s %-22s %.3f",
                    ("[" + ids(h.primitives) + "]").c_str(), h.pattern.c_str(), h.grade);
      table += line;
      if (!h.accepted()) table += "  rejected: " + h.rejection;
      table += "\n";
    }
    out["parts"][part.name] = list;
  }
  if (a.json)
    std::cout << out.dump(2) << "\n";
  else
    std::cout << "class " << model->id() << " on " << a.scan << " (" << seg.parts.size()
              << " primitive parts)\n"
              << table;
}

}  // namespace

void addHypothesesCommand(CLI::App& app) {
  auto args = std::make_shared<HypothesesArgs>();
  CLI::App* cmd = app.add_subcommand(
      "hypotheses", "the hypotheses each recognizer of a class proposes on one scan");
  cmd->add_option("SCAN", args->scan, "scan file (.pcd, .ply, .xyz)")->required();
  cmd->add_option("--class", args->class_name,
                  "class name (a file of classes.d/), or name/variant for one of its variants")
      ->required();
  cmd->add_flag("--json", args->json, "print {class, parts: {part: [hypotheses]}} as JSON");
  cmd->add_flag("--verbose", args->verbose,
                "also list rejected hypotheses with their reasons, and measurements");
  cmd->add_option("--classes", args->classes_dir, "folder of class files (default: bundled)");
  cmd->add_option("--patterns", args->patterns_dir,
                  "folder of design-pattern files (default: bundled)");
  cmd->add_option("--units", args->units, "length unit of the scan file")
      ->check(CLI::IsMember({"m", "cm", "mm"}));
  cmd->add_option("--up", args->up,
                  "'ground' (find the support plane) or X,Y,Z in the sensor frame");
  addStrideOption(*cmd, args->stride);
  cmd->callback([args] { runHypotheses(*args); });
}

}  // namespace fclass::cli

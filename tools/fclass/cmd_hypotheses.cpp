// `fclass hypotheses SCAN --class NAME [--json] [--verbose] [--given PART=IDS]... [--classes DIR]
// [--patterns DIR] [--units m|cm|mm] [--up ground|X,Y,Z] [--stride N]`: for every functional part
// of one class, the hypotheses its recognizer proposes on the scan, best first (no search). For
// inspecting and tuning recognizers and class files (DESIGN.md, command line). --verbose adds the
// rejected hypotheses with their reasons. Without --given no part gets a cue beyond the ground;
// `--given seat=5` takes the accepted seat hypothesis made of primitive part 5 as realized, and
// every part its cues reach (the class file's `cues:`) is proposed under them, as the search
// would: why does the support fail under this seat?
#include <algorithm>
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
#include "engine/search/knowledge_repository.h"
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
  /// PART=ID[,ID...]: the part realized by the accepted hypothesis of exactly these
  /// primitive parts.
  std::vector<std::string> given;
};

/// A --given value parsed: the part's index in the model and its primitive part ids,
/// ascending (as Hypothesis::primitives).
struct GivenPart {
  size_t part = 0;
  std::vector<int> primitives;
};

GivenPart parseGiven(const std::string& text, const ClassModel& model) {
  const std::string form = "--given " + text + ": expected PART=ID[,ID...]";
  const size_t eq = text.find('=');
  if (eq == std::string::npos) throw InputError(form);
  const std::string name = text.substr(0, eq);
  GivenPart g;
  g.part = model.parts.size();
  std::vector<std::string> names;
  for (size_t i = 0; i < model.parts.size(); ++i) {
    names.push_back(model.parts[i].name);
    if (model.parts[i].name == name) g.part = i;
  }
  if (g.part == model.parts.size())
    throw InputError("--given " + text + ": " + model.id() + " has no part '" + name +
                     "' (its parts: " + joinIds(names) + ")");
  std::string rest = text.substr(eq + 1);
  size_t at = 0;
  while (at <= rest.size()) {
    const size_t comma = std::min(rest.find(',', at), rest.size());
    const std::string id = rest.substr(at, comma - at);
    if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos || id.size() > 6)
      throw InputError(form);
    g.primitives.push_back(std::stoi(id));
    at = comma + 1;
  }
  std::sort(g.primitives.begin(), g.primitives.end());
  return g;
}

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
  std::vector<GivenPart> given;
  for (const std::string& text : a.given) {
    given.push_back(parseGiven(text, *model));
    for (size_t k = 0; k + 1 < given.size(); ++k)
      if (given[k].part == given.back().part)
        throw InputError("--given " + text + ": part '" + model->parts[given.back().part].name +
                         "' is given twice");
  }
  const KnowledgeRepository repository(*model);
  std::vector<const Hypothesis*> assigned(model->parts.size(), nullptr);
  std::vector<std::vector<Hypothesis>> proposed(model->parts.size());
  std::vector<bool> done(model->parts.size(), false);
  auto propose = [&](size_t i) {
    const PartModel& part = model->parts[i];
    const RecognizerImpl* impl = recognizerImpls().find(part.recognizer);
    if (!impl) throw std::logic_error("no implementation for recognizer " + part.recognizer);
    std::vector<const DesignPattern*> patterns;
    if (const DesignPatternSet* set = library.patternsFor(part.recognizer))
      patterns = selectPatterns(*set, part.design_patterns);
    const CueSet cues = repository.cuesFor(i, assigned);
    const RecognizerCall call{seg, part.params, patterns, cues, &space};
    proposed[i] = impl->propose(call);
    done[i] = true;
    return impl->estimateCount(call);
  };
  // The given parts first, each once the parts that feed it cues are realized (the
  // search's order), so that what a given part passes on is what the search would see.
  std::vector<double> estimates(model->parts.size(), 0);
  for (size_t pass = 0; pass < given.size(); ++pass)
    for (const GivenPart& g : given) {
      if (done[g.part]) continue;
      bool ready = true;
      for (size_t from : repository.generatingGivers(g.part))
        for (const GivenPart& other : given) ready &= other.part != from || done[from];
      if (!ready) continue;
      estimates[g.part] = propose(g.part);
      for (const Hypothesis& h : proposed[g.part])
        if (h.accepted() && h.primitives == g.primitives) {
          assigned[g.part] = &h;
          break;
        }
      if (!assigned[g.part]) {
        std::string why = "no hypothesis";
        for (const Hypothesis& h : proposed[g.part])
          if (h.primitives == g.primitives) {
            why = h.pattern + " rejected: " + h.rejection;
            break;
          }
        throw InputError("--given " + model->parts[g.part].name + "=" + ids(g.primitives) +
                         ": no accepted hypothesis of these parts (" + why + ")");
      }
    }
  for (size_t i = 0; i < model->parts.size(); ++i)
    if (!done[i]) estimates[i] = propose(i);

  std::string table;
  char line[256];
  for (size_t i = 0; i < model->parts.size(); ++i) {
    const PartModel& part = model->parts[i];
    const std::vector<Hypothesis>& hs = proposed[i];
    nlohmann::json list = nlohmann::json::array();
    int accepted = 0, rejected = 0;
    for (const Hypothesis& h : hs) (h.accepted() ? accepted : rejected)++;
    std::snprintf(line, sizeof line, "%s (%s): %d hypotheses, %d rejected, n_h estimate %.0f",
                  part.name.c_str(), part.recognizer.c_str(), accepted, rejected, estimates[i]);
    table += line;
    if (assigned[i]) table += ", given [" + ids(assigned[i]->primitives) + "]";
    const CueSet cues = repository.cuesFor(i, assigned);
    for (const Cue& c : cues.all())
      table += (&c == &cues.all().front() ? "; cues: " : ", ") + c.id + " from " + c.from;
    table += "\n";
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
    if (assigned[i]) out["given"][part.name] = assigned[i]->primitives;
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
  cmd->add_option("--given", args->given,
                  "PART=ID[,ID...]: take that part as realized by the accepted hypothesis of "
                  "exactly these primitive parts, and propose the parts its cues reach under "
                  "them (repeatable)");
  addStrideOption(*cmd, args->stride);
  cmd->callback([args] { runHypotheses(*args); });
}

}  // namespace fclass::cli

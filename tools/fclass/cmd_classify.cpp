// `fclass classify SCAN [--json] [--units m|cm|mm] [--up ground|X,Y,Z] [--stride N]
// [--classes DIR] [--patterns DIR] [--only CLASS,…] [--order probabilistic|arbitrary]
// [--no-whole-object-test] [--trace FILE] [--max-expansions N] [--no-timing]`:
// the main job (DESIGN.md, command line).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "engine/core/error.h"
#include "engine/report/classification_json.h"
#include "engine/report/classification_table.h"
#include "engine/search/classifier.h"
#include "tools/fclass/classify_pipeline.h"
#include "tools/fclass/commands.h"
#include "tools/fclass/stride_option.h"
#include "tools/fclass/verification_args.h"

namespace fclass::cli {
namespace {

struct ClassifyArgs {
  std::string scan;
  bool json = false;
  std::string units = "m";
  std::string up = "ground";
  int stride = 1;
  VerificationArgs verification;
  std::string trace;
  std::size_t max_expansions = SearchOptions{}.max_expansions;
  bool no_timing = false;
};

double round1(double v) { return std::round(v * 10) / 10; }

void runClassify(const ClassifyArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  const ModelLibrary library = a.verification.loadLibrary();
  const double load_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

  PipelineOptions options;
  options.units = a.units;
  options.up = a.up;
  options.stride = a.stride;
  a.verification.applyTo(options);
  options.search.max_expansions = a.max_expansions;
  options.trace = a.trace;
  const PipelineResult r = classifyFile(a.scan, library, options);

  if (a.json) {
    nlohmann::json j = classificationToJson(r.classification, r.segmented);
    if (!a.no_timing)
      j["timing_ms"] = {{"load", round1(load_ms + r.read_ms)},
                        {"segment", round1(r.segment_ms)},
                        {"classify", round1(r.classify_ms)},
                        {"total", round1(load_ms + r.read_ms + r.segment_ms + r.classify_ms)}};
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << classificationTable(r.classification, r.segmented);
    if (!a.no_timing)
      std::printf("time: load %.1f ms, segment %.1f ms, classify %.1f ms\n", load_ms + r.read_ms,
                  r.segment_ms, r.classify_ms);
  }
}

}  // namespace

void addClassifyCommand(CLI::App& app) {
  auto args = std::make_shared<ClassifyArgs>();
  CLI::App* cmd = app.add_subcommand("classify", "classify the object in a scan by its function");
  cmd->add_option("SCAN", args->scan, "scan file (.pcd, .ply, .xyz)")->required();
  cmd->add_flag("--json", args->json, "print the result as JSON");
  cmd->add_option("--units", args->units, "length unit of the scan file")
      ->check(CLI::IsMember({"m", "cm", "mm"}));
  cmd->add_option("--up", args->up,
                  "'ground' (find the support plane) or X,Y,Z in the sensor frame");
  addStrideOption(*cmd, args->stride);
  args->verification.addTo(*cmd);
  cmd->add_option("--trace", args->trace,
                  "write the verification trees (JSON, or Graphviz DOT for *.dot)");
  cmd->add_option("--max-expansions", args->max_expansions,
                  "search budget per class; past it the verdict is undecided")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000000}));
  cmd->add_flag("--no-timing", args->no_timing,
                "leave out timings, so that the output is byte-for-byte reproducible");
  cmd->callback([args] { runClassify(*args); });
}

}  // namespace fclass::cli

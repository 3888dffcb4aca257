#include "tools/fclass/classify_pipeline.h"

#include <algorithm>
#include <chrono>
#include <fstream>

#include "engine/core/error.h"
#include "engine/io/scan_reader.h"
#include "engine/model/bundled_paths.h"
#include "engine/parts/segment_scan.h"
#include "engine/recognizers/builtin_catalog.h"
#include "engine/report/classification_json.h"

namespace fclass::cli {

namespace {
double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

ModelLibrary loadRunnableLibrary(const std::string& classes_dir, const std::string& patterns_dir,
                                 const std::vector<std::string>& only) {
  const Catalog& catalog = builtinCatalog();
  ModelLibrary library =
      loadModelLibrary({classes_dir.empty() ? bundledClassesDir() : classes_dir,
                        patterns_dir.empty() ? bundledPatternsDir() : patterns_dir},
                       catalog);
  std::vector<Diagnostic> unbuilt;
  for (const ClassModel& c : library.classes) {
    if (!c.selectedBy(only)) continue;
    for (Diagnostic& d : unimplementedComponents(c, catalog)) unbuilt.push_back(std::move(d));
  }
  if (!unbuilt.empty()) throw InputError(std::move(unbuilt));
  return library;
}

PipelineResult classifyFile(const std::string& path, const ModelLibrary& library,
                            const PipelineOptions& options) {
  PipelineResult out;
  const auto t0 = std::chrono::steady_clock::now();
  ReadOptions ro;
  ro.units = options.units;
  ro.stride = options.stride;
  out.scan = readScan(path, ro);
  const Scan& scan = out.scan;
  out.read_ms = msSince(t0);

  const auto t1 = std::chrono::steady_clock::now();
  SegmentOptions so;
  so.lowlevel.up = parseUpVector(options.up);
  out.segmented = segmentScan(scan, so);
  if (out.segmented.source.empty()) out.segmented.source = path;
  const SpaceOracle space(scan, out.segmented.sensor_to_object, so.oracle);
  out.segment_ms = msSince(t1);

  const auto t2 = std::chrono::steady_clock::now();
  out.classification =
      classify(library, builtinCatalog(), out.segmented, &space, options.search, options.only);
  out.classify_ms = msSince(t2);

  if (!options.trace.empty()) {
    std::ofstream f(options.trace, std::ios::binary);
    const std::string& t = options.trace;
    const bool dot = t.size() > 4 && t.substr(t.size() - 4) == ".dot";
    f << (dot ? traceToDot(out.classification) : traceToJson(out.classification).dump(2) + "\n");
    if (!f) throw InputError(SourceLocation{t, 0, 0}, "cannot write the trace");
  }
  return out;
}

}  // namespace fclass::cli

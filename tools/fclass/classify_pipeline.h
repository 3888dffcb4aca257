// Reading, segmenting and classifying one scan file: the pipeline shared by
// `fclass classify` and `fclass batch`.
#pragma once

#include <string>
#include <vector>

#include "engine/io/scan.h"
#include "engine/model/model_library.h"
#include "engine/parts/segmented_scan.h"
#include "engine/search/classifier.h"

namespace fclass::cli {

struct PipelineOptions {
  std::string units = "m";    ///< length unit of the scan file
  std::string up = "ground";  ///< "ground" or X,Y,Z in the sensor frame
  int stride = 1;             ///< ReadOptions::stride
  SearchOptions search;
  std::vector<std::string> only;  ///< classes to verify (empty: all)
  std::string trace;              ///< file for the verification trees (empty: none)
};

struct PipelineResult {
  Scan scan;  ///< as read (for pictures of the segmentation)
  SegmentedScan segmented;
  Classification classification;
  double read_ms = 0, segment_ms = 0, classify_ms = 0;  ///< wall-clock, informational
};

/// Loads the class and pattern files (bundled ones for empty folders) and checks that
/// every class to verify can run in this build. Throws InputError.
ModelLibrary loadRunnableLibrary(const std::string& classes_dir, const std::string& patterns_dir,
                                 const std::vector<std::string>& only);

/// Reads `path`, segments it and verifies the classes. Throws InputError for bad input.
PipelineResult classifyFile(const std::string& path, const ModelLibrary& library,
                            const PipelineOptions& options);

}  // namespace fclass::cli

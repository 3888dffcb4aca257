// The command-line options that choose what is verified and how, shared by
// `fclass classify` and `fclass batch`: --classes, --patterns, --only, --order and
// --no-whole-object-test.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "engine/model/model_library.h"
#include "tools/fclass/classify_pipeline.h"

namespace fclass::cli {

struct VerificationArgs {
  std::string classes_dir, patterns_dir;  ///< empty: the bundled files
  std::vector<std::string> only;          ///< classes to verify (empty: all)
  std::string order = "probabilistic";    ///< "probabilistic" or "arbitrary"
  bool no_whole_object_test = false;
  bool interleave = false;   ///< verify the classes together (SearchOptions::interleave)
  bool class_index = false;  ///< skip impossible classes (SearchOptions::class_index)

  /// Registers the options on `cmd`; `this` must outlive the command's callback.
  void addTo(CLI::App& cmd);
  /// Loads the classes to verify (loadRunnableLibrary). Throws InputError.
  ModelLibrary loadLibrary() const;
  /// Sets the search ordering, the whole-object tests and `only` of `options`.
  void applyTo(PipelineOptions& options) const;
};

}  // namespace fclass::cli

// Loading and validating the declarative model: class files and design-pattern files.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "engine/model/class_model.h"
#include "engine/model/component_spec.h"
#include "engine/model/design_pattern.h"

namespace fclass {

/// Everything the interpreter knows after loading: classes and pattern sets.
struct ModelLibrary {
  std::vector<ClassModel> classes;                   ///< sorted by id ("name/variant")
  std::map<std::string, DesignPatternSet> patterns;  ///< by generic part id

  /// The class of this id ("name/variant"), else the first class of this name (its main
  /// description sorts first); null when none.
  const ClassModel* findClass(const std::string& id) const;
  const DesignPatternSet* patternsFor(const std::string& generic_part) const;
};

struct LoadOptions {
  /// Files larger than this are refused before parsing (bytes).
  size_t max_file_bytes = 1 << 20;
  /// Deeper nesting of YAML collections is refused before parsing.
  int max_nesting_depth = 64;
};

/// Loads every class and design-pattern file among `paths` (files, or folders whose
/// *.yaml / *.yml files are read in name order). A file is a class file when it has a
/// `class:` key and a pattern file when it has `generic_part:`. Loading is strict and
/// complete: all files are read and cross-checked before anything is returned, and
/// every problem of every file is reported at once.
/// @throws InputError with one Diagnostic per problem (`file:line:column: key: msg`).
ModelLibrary loadModelLibrary(const std::vector<std::string>& paths, const Catalog& catalog,
                              const LoadOptions& options = {});

/// The same, but collecting problems into `diagnostics` instead of throwing; returns
/// what could be loaded (for tools that report and go on).
ModelLibrary loadModelLibrary(const std::vector<std::string>& paths, const Catalog& catalog,
                              std::vector<Diagnostic>& diagnostics,
                              const LoadOptions& options = {});

/// Loads from in-memory text (`name` is used in locations); for fuzzing and tests.
ModelLibrary loadModelText(const std::vector<std::pair<std::string, std::string>>& files,
                           const Catalog& catalog, std::vector<Diagnostic>& diagnostics,
                           const LoadOptions& options = {});

/// Problems that keep `model` from running in this build: parts, relations and tests
/// whose components are declared but not implemented.
std::vector<Diagnostic> unimplementedComponents(const ClassModel& model, const Catalog& catalog);

}  // namespace fclass

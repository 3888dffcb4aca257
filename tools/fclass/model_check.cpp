#include "tools/fclass/model_check.h"

#include <fstream>
#include <iostream>

#include "engine/core/error.h"
#include "engine/model/bundled_paths.h"
#include "engine/model/model_library.h"
#include "engine/model/schema_generator.h"
#include "engine/recognizers/builtin_catalog.h"

namespace fclass::cli {

void addCheckOptions(CLI::App& app, CheckOptions& options) {
  app.add_option("paths", options.paths,
                 "class / design-pattern files or folders (default: the bundled classes.d and "
                 "design_patterns)");
  app.add_option("--dump-schema", options.dump_schema, "print a generated JSON Schema and stop")
      ->check(CLI::IsMember({"class", "design_pattern"}));
  app.add_option("--write-schemas", options.write_schemas,
                 "write every generated JSON Schema into this folder and stop");
  app.add_flag("-q,--quiet", options.quiet, "print nothing when all files are valid");
}

int runCheck(const CheckOptions& options) {
  const Catalog& catalog = builtinCatalog();
  if (!options.dump_schema.empty()) {
    std::cout << schemaText(options.dump_schema + ".schema.json", catalog);
    return 0;
  }
  if (!options.write_schemas.empty()) {
    for (const std::string& name : schemaFileNames()) {
      const std::string path = options.write_schemas + "/" + name;
      std::ofstream out(path, std::ios::binary);
      out << schemaText(name, catalog);
      if (!out) throw InputError(SourceLocation{path, 0, 0}, "cannot write");
      if (!options.quiet) std::cout << "wrote " << path << "\n";
    }
    return 0;
  }
  std::vector<std::string> paths = options.paths;
  if (paths.empty()) paths = {bundledClassesDir(), bundledPatternsDir()};
  std::vector<Diagnostic> diagnostics;
  ModelLibrary library = loadModelLibrary(paths, catalog, diagnostics);
  if (library.patterns.empty() && !library.classes.empty()) {
    // Class files checked on their own resolve design patterns against the bundled ones.
    diagnostics.clear();
    paths.push_back(bundledPatternsDir());
    library = loadModelLibrary(paths, catalog, diagnostics);
  }
  for (const Diagnostic& d : diagnostics) std::cerr << d.str() << "\n";
  if (!diagnostics.empty()) {
    std::cerr << "fclass-check: " << diagnostics.size()
              << (diagnostics.size() == 1 ? " problem" : " problems") << " found\n";
    return 2;
  }
  if (!options.quiet)
    std::cout << "fclass-check: " << library.classes.size() << " classes and "
              << library.patterns.size() << " design-pattern sets are valid\n";
  return 0;
}

}  // namespace fclass::cli

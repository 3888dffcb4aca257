// The schema check shared by `fclass check` and `fclass-check`.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace fclass::cli {

struct CheckOptions {
  std::vector<std::string> paths;  ///< files or folders; empty: the bundled ones
  std::string dump_schema;         ///< "class" or "design_pattern": print it and stop
  std::string write_schemas;       ///< folder to write every schema into, then stop
  bool quiet = false;              ///< no summary line on success
};

/// Adds the options of the check to `app` (a subcommand or a whole program).
void addCheckOptions(CLI::App& app, CheckOptions& options);

/// Validates class and design-pattern files: every problem on stderr as
/// `file:line:column: key.path: message`; returns 0 when all are valid, else 2.
int runCheck(const CheckOptions& options);

}  // namespace fclass::cli

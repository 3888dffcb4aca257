// Parsing and running an fclass command line, with the exit-code contract of both
// programs that serve `fclass` commands (fclass and its scanner helper).
#pragma once

#include <CLI/CLI.hpp>

namespace fclass::cli {

/// Parses `argv` into `app` and runs the chosen command. Returns the exit code: 0 ran
/// (whatever the verdict) or printed help, 2 bad usage or invalid input (each problem on
/// one "fclass: " line of stderr), 1 internal failure; a command that reported its own
/// problems throws CLI::RuntimeError with its code.
int runApp(CLI::App& app, int argc, char** argv);

}  // namespace fclass::cli

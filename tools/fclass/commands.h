// The subcommands of the `fclass` program. Each lives in its own cmd_<name>.cpp and
// adds itself to the CLI11 app; `commandManifest()` lists them in help order.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <vector>

namespace fclass::cli {

using AddCommand = std::function<void(CLI::App& app)>;

/// Every subcommand's registration, in the order `fclass --help` shows them. `scan` and
/// `synth` are stubs that hand `argv` (main's, null-terminated) to the scanner helper.
std::vector<AddCommand> commandManifest(char** argv);

void addCheckCommand(CLI::App& app);
void addSegmentCommand(CLI::App& app);
void addHypothesesCommand(CLI::App& app);
void addClassifyCommand(CLI::App& app);
void addBatchCommand(CLI::App& app);
void addBatchMergeCommand(CLI::App& app);

/// The scanner helper's commands (fclass-scanner, scanner_commands.h).
void addScanCommand(CLI::App& app);
void addSynthCommand(CLI::App& app);

}  // namespace fclass::cli

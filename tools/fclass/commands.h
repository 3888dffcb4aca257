// The subcommands of the `fclass` program. Each lives in its own cmd_<name>.cpp and
// adds itself to the CLI11 app; `commandManifest()` lists them in help order.
#pragma once

#include <CLI/CLI.hpp>
#include <vector>

namespace fclass::cli {

using AddCommand = void (*)(CLI::App& app);

/// Every subcommand's registration function, in the order `fclass --help` shows them.
const std::vector<AddCommand>& commandManifest();

void addCheckCommand(CLI::App& app);
void addScanCommand(CLI::App& app);
void addSynthCommand(CLI::App& app);
void addSegmentCommand(CLI::App& app);
void addHypothesesCommand(CLI::App& app);
void addClassifyCommand(CLI::App& app);
void addBatchCommand(CLI::App& app);

}  // namespace fclass::cli

// The commands that need the virtual range scanner (Embree, Assimp): `scan` and `synth`.
// They run in a helper program, fclass-scanner, built and installed next to fclass, which
// hands them over by exec: linking those libraries into fclass itself cost every other
// command about 7 ms of start-up (loading and relocating them), a sixth of segmenting a
// small scan.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace fclass::cli {

struct ScannerCommand {
  const char* name;
  const char* description;
};

/// `scan` and `synth`, in `fclass --help` order, with the descriptions both programs show.
const std::vector<ScannerCommand>& scannerCommands();
const ScannerCommand& scannerCommand(const std::string& name);

/// Where fclass looks for the helper: fclass-scanner in the directory of the running
/// executable.
std::string scannerHelperPath();

/// Lists `command` in fclass's help and, when it is given, replaces the process by the
/// helper with fclass's own arguments (`argv`, null-terminated, as main received it): the
/// helper parses them, so `fclass scan --help` shows the real options. Only a failed exec
/// returns, after a one-line error on stderr, as exit code 1.
void addScannerCommandStub(CLI::App& app, const ScannerCommand& command, char** argv);

}  // namespace fclass::cli

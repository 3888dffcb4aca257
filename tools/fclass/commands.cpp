#include "tools/fclass/commands.h"

#include "tools/fclass/scanner_commands.h"

namespace fclass::cli {

std::vector<AddCommand> commandManifest(char** argv) {
  auto stub = [argv](const char* name) {
    return [argv, name](CLI::App& app) { addScannerCommandStub(app, scannerCommand(name), argv); };
  };
  return {
      addCheckCommand,      stub("scan"),       stub("synth"),   addSegmentCommand,
      addHypothesesCommand, addClassifyCommand, addBatchCommand, addBatchMergeCommand,
  };
}

}  // namespace fclass::cli

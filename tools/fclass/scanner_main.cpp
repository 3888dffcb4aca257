// fclass-scanner: the `fclass scan` and `fclass synth` commands (tools/fclass/
// scanner_commands.h says why they live in a program of their own). fclass starts it with
// its own arguments, so usage and errors read as fclass's.
#include <CLI/CLI.hpp>

#include "engine/core/heap_setup.h"
#include "tools/fclass/commands.h"
#include "tools/fclass/run_app.h"

int main(int argc, char** argv) {
  fclass::setUpHeapForFrames();  // synth renders frame after frame, as fclass segments them
  CLI::App app{"fclass - classify objects in raw range images by their function"};
  app.require_subcommand(1);
  fclass::cli::addScanCommand(app);
  fclass::cli::addSynthCommand(app);
  return fclass::cli::runApp(app, argc, argv);
}

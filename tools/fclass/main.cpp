// fclass: command-line front end over the engine library.
// Exit codes: 0 ran (whatever the verdict), 2 bad usage or invalid input, 1 internal failure.
#include <CLI/CLI.hpp>

#include "engine/core/heap_setup.h"
#include "tools/fclass/commands.h"
#include "tools/fclass/run_app.h"

int main(int argc, char** argv) {
  fclass::setUpHeapForFrames();
  CLI::App app{"fclass - classify objects in raw range images by their function"};
  app.require_subcommand(1);
  for (const auto& add : fclass::cli::commandManifest(argv)) add(app);
  return fclass::cli::runApp(app, argc, argv);
}

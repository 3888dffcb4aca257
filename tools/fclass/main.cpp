// fclass: command-line front end over the engine library.
// Exit codes: 0 ran (whatever the verdict), 2 bad usage or invalid input, 1 internal failure.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "engine/core/error.h"
#include "engine/core/heap_setup.h"
#include "tools/fclass/commands.h"

int main(int argc, char** argv) {
  fclass::setUpHeapForFrames();
  CLI::App app{"fclass - classify objects in raw range images by their function"};
  app.require_subcommand(1);
  for (fclass::cli::AddCommand add : fclass::cli::commandManifest()) add(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a command that reported its own problems on stderr
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::cerr << "fclass: " << e.what() << "\n";
    return 2;
  } catch (const fclass::InputError& e) {
    for (const fclass::Diagnostic& d : e.diagnostics()) std::cerr << "fclass: " << d.str() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "fclass: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

// fclass: command-line front end over the engine library.
// Exit codes: 0 ran (whatever the verdict), 2 bad usage or invalid input, 1 internal failure.
#include <malloc.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "engine/core/error.h"
#include "tools/fclass/commands.h"

int main(int argc, char** argv) {
  // The stages allocate and free frame-sized buffers (a 640x480 frame's normals, labels,
  // flags: 0.3-4 MB each) one after another. glibc's defaults map each from the kernel and
  // give it back on free, so every stage paid page faults on fresh zeroed pages (about a
  // fifth of a segment run). Blocks up to 32 MiB now come from the heap, which is kept.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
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

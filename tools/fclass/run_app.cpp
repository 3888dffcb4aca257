#include "tools/fclass/run_app.h"

#include <exception>
#include <iostream>

#include "engine/core/error.h"

namespace fclass::cli {

int runApp(CLI::App& app, int argc, char** argv) {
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

}  // namespace fclass::cli

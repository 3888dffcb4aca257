// fclass-check: validates class and design-pattern files (exit 0 valid, 2 invalid).
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "engine/core/error.h"
#include "tools/fclass/model_check.h"

int main(int argc, char** argv) {
  CLI::App app{"fclass-check - validate fclass class and design-pattern files"};
  fclass::cli::CheckOptions options;
  fclass::cli::addCheckOptions(app, options);
  try {
    app.parse(argc, argv);
    return fclass::cli::runCheck(options);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "fclass-check: " << e.what() << "\n";
    return 2;
  } catch (const fclass::InputError& e) {
    for (const fclass::Diagnostic& d : e.diagnostics())
      std::cerr << "fclass-check: " << d.str() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "fclass-check: internal error: " << e.what() << "\n";
    return 1;
  }
}

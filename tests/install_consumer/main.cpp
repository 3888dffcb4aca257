// Loads the installed class and design-pattern files with the installed engine.
// Usage: consumer DATA_DIR   (DATA_DIR: <prefix>/share/fclass)
#include <exception>
#include <iostream>
#include <string>

#include "engine/core/error.h"
#include "engine/model/model_library.h"
#include "engine/recognizers/builtin_catalog.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: consumer DATA_DIR\n";
    return 2;
  }
  const std::string data = argv[1];
  try {
    const fclass::ModelLibrary library = fclass::loadModelLibrary(
        {data + "/classes.d", data + "/design_patterns"}, fclass::builtinCatalog());
    std::cout << "consumer: " << library.classes.size() << " classes and "
              << library.patterns.size() << " design-pattern sets loaded\n";
    return library.classes.empty() ? 1 : 0;
  } catch (const fclass::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "consumer: " << e.what() << "\n";
    return 1;
  }
}

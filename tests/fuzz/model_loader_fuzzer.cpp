// libFuzzer target for the model loader (the code behind fclass-check): the input is
// split at NUL bytes into up to three model files, so that one input exercises the
// pre-parse text checks, the YAML parser, the strict readers and the cross-file checks
// (duplicate classes and pattern sets, pattern references). Any exception escaping the
// loader, any crash, leak, undefined behaviour or hang is a bug.
//
// Build and run: tools/fuzz.sh [SECONDS]   (clang-14, -DFCLASS_FUZZ=ON, build-fuzz/).
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "engine/model/model_library.h"
#include "engine/recognizers/builtin_catalog.h"
#include "tests/fuzz/split_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::vector<fclass::Diagnostic> diagnostics;
  fclass::loadModelText(fclass::fuzz::splitInput(input), fclass::builtinCatalog(), diagnostics);
  // Every problem is one line `file:line:column: key.path: message` naming an input file.
  for (const fclass::Diagnostic& d : diagnostics)
    if (d.str().find('\n') != std::string::npos || d.where.file.rfind("fuzz_", 0) != 0 ||
        d.message.empty())
      __builtin_trap();
  return 0;
}

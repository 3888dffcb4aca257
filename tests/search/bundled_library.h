// Test helper: the bundled classes and design patterns, loaded once per test process.
#pragma once

#include "engine/model/bundled_paths.h"
#include "engine/model/model_library.h"
#include "engine/recognizers/builtin_catalog.h"

namespace fclass::test {

inline const ModelLibrary& bundledLibrary() {
  static const ModelLibrary lib =
      loadModelLibrary({bundledClassesDir(), bundledPatternsDir()}, builtinCatalog());
  return lib;
}

}  // namespace fclass::test

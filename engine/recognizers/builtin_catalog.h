// The catalog of every built-in component: recognizers, relations, whole-object tests.
#pragma once

#include "engine/model/component_spec.h"

namespace fclass {

/// Adds the declaration of every built-in recognizer.
void addBuiltinRecognizers(Catalog& catalog);

/// Recognizers, relations and tests of this build (built once, shared).
const Catalog& builtinCatalog();

}  // namespace fclass

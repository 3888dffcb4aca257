// The manifest of built-in relations and whole-object tests.
#pragma once

#include "engine/model/component_spec.h"

namespace fclass {

/// Adds the declaration of every built-in relation and whole-object test.
void addBuiltinRelations(Catalog& catalog);

}  // namespace fclass

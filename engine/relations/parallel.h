// parallel: two parts whose directions are parallel.
#pragma once

#include "engine/model/component_spec.h"

namespace fclass {

/// Declaration: parameters and roles.
ComponentSpec parallelSpec();

}  // namespace fclass

// similar_size: two parts of similar area and extent.
#pragma once

#include "engine/model/component_spec.h"

namespace fclass {

/// Declaration: parameters and roles.
ComponentSpec similarSizeSpec();

}  // namespace fclass

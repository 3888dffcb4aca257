// leg: a stick, or several sticks joined, reaching from the ground up to a part it holds
// (paper 4.3.1).
#pragma once

#include "engine/model/component_spec.h"

namespace fclass {

/// Declaration: parameters, realizations, cues. Reads supported_surface; writes nothing.
ComponentSpec legSpec();

}  // namespace fclass

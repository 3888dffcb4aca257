// wing: a plate attached to a central part (paper 4.3.1).
#pragma once

#include "engine/model/component_spec.h"

namespace fclass {

/// Declaration: parameters, realizations, cues. Reads attachment; writes nothing.
ComponentSpec wingSpec();

}  // namespace fclass

// support_to_ground: what holds a part at a height above the ground and keeps it stable — legs, one
// leg with a base, or a blob (paper 4.3.1, fig. 10).
#pragma once

#include "engine/model/component_spec.h"
#include "engine/recognizers/recognizer.h"

namespace fclass {

/// Declaration: parameters, realizations, cues. Reads supported_surface; writes support_top.
ComponentSpec supportToGroundSpec();

/// The geometry (see the .cpp for the tests and measurements), registered by id.
RecognizerImpl supportToGroundImpl();

}  // namespace fclass

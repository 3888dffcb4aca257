// off_ground_support: two wings of the same size and surface sharing a normal (a plane model's
// wings), paper 4.3.1.
#pragma once

#include "engine/model/component_spec.h"
#include "engine/recognizers/recognizer.h"

namespace fclass {

/// Declaration: parameters, realizations, cues. Reads attachment; writes wing_normal and
/// attachment.
ComponentSpec offGroundSupportSpec();

/// The geometry (see the .cpp for the tests and measurements), registered by id.
RecognizerImpl offGroundSupportImpl();

}  // namespace fclass

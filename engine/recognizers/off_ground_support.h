// off_ground_support: two wings of the same size and surface sharing a normal (an airplane's
// wings), paper 4.3.1.
#pragma once

#include "engine/model/component_spec.h"

namespace fclass {

/// Declaration: parameters, realizations, cues. Reads attachment; writes wing_normal and
/// attachment.
ComponentSpec offGroundSupportSpec();

}  // namespace fclass

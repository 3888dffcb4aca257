// placeable: a flat part on which something is placed (a seat, a back support, a
// working surface, a mattress), paper sections 3.1 and 4.3.1.
#pragma once

#include "engine/model/component_spec.h"
#include "engine/recognizers/recognizer.h"

namespace fclass {

/// Declaration: parameters, realizations, cues. Reads support_top and attachment;
/// writes supported_surface and attachment.
ComponentSpec placeableSpec();

/// The geometry (see the .cpp for the tests and measurements), registered by id.
RecognizerImpl placeableImpl();

}  // namespace fclass

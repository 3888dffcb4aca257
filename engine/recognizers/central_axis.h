// central_axis: a possibly deformed stick that unifies the other parts of a symmetric object (a
// fuselage, a canopy shaft), paper 4.3.1.
#pragma once

#include "engine/model/component_spec.h"
#include "engine/recognizers/recognizer.h"

namespace fclass {

/// Declaration: parameters, realizations, cues. Reads nothing; writes attachment.
ComponentSpec centralAxisSpec();

/// The geometry (see the .cpp for the tests and measurements), registered by id.
RecognizerImpl centralAxisImpl();

}  // namespace fclass

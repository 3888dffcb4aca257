// container: a concavity that can hold contents — a cylindrical part or a convex and a concave
// plate in occlusion, with an aperture (paper 4.2, 4.3.1).
#pragma once

#include "engine/model/component_spec.h"
#include "engine/recognizers/recognizer.h"

namespace fclass {

/// Declaration: parameters, realizations, cues. Reads nothing; writes attachment.
ComponentSpec containerSpec();

/// The geometry (see the .cpp for the tests and measurements), registered by id.
RecognizerImpl containerImpl();

}  // namespace fclass

// stabilizer: a surface giving vertical stability (one small wing) or horizontal stability (two
// similar small wings), paper 4.3.1.
#pragma once

#include "engine/model/component_spec.h"
#include "engine/recognizers/recognizer.h"

namespace fclass {

/// Declaration: parameters, realizations, cues. Reads attachment and wing_normal; writes nothing.
ComponentSpec stabilizerSpec();

/// The geometry (see the .cpp for the tests and measurements), registered by id.
RecognizerImpl stabilizerImpl();

}  // namespace fclass

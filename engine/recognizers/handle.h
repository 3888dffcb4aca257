// handle: a part that lets a person grasp the object it is attached to (paper 4.3.1).
#pragma once

#include "engine/model/component_spec.h"
#include "engine/recognizers/recognizer.h"

namespace fclass {

/// Declaration: parameters, realizations, cues. Reads attachment; writes nothing.
ComponentSpec handleSpec();

/// The geometry (see the .cpp for the tests and measurements), registered by id.
RecognizerImpl handleImpl();

}  // namespace fclass

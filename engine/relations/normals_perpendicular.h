// normals_perpendicular: the surface normals of two plate parts are at right angles (airplane wings
// and vertical stabilizer, paper 4.3.2).
#pragma once

#include "engine/model/component_spec.h"

namespace fclass {

/// Declaration: parameters and roles.
ComponentSpec normalsPerpendicularSpec();

}  // namespace fclass

// perpendicular: two parts whose directions (plate normals, stick axes) are at right angles.
#pragma once

#include "engine/model/component_spec.h"

namespace fclass {

/// Declaration: parameters and roles.
ComponentSpec perpendicularSpec();

}  // namespace fclass

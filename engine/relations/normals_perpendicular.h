// normals_perpendicular: the surface normals of two plate parts are at right angles (wings
// and vertical stabilizer, paper 4.3.2).
#pragma once

#include "engine/model/component_spec.h"
#include "engine/relations/relation.h"

namespace fclass {

/// Declaration: parameters and roles.
ComponentSpec normalsPerpendicularSpec();

/// The geometry, registered under the spec's id.
RelationImpl normalsPerpendicularImpl();

}  // namespace fclass

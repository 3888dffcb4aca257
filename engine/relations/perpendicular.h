// perpendicular: two parts whose directions (plate normals, stick axes) are at right angles.
#pragma once

#include "engine/model/component_spec.h"
#include "engine/relations/relation.h"

namespace fclass {

/// Declaration: parameters and roles.
ComponentSpec perpendicularSpec();

/// The geometry, registered under the spec's id.
RelationImpl perpendicularImpl();

}  // namespace fclass

// all_connected_to: whole-object test that every found part is connected to one hub part (a
// fuselage, paper 5.5).
#pragma once

#include "engine/model/component_spec.h"
#include "engine/relations/relation.h"

namespace fclass {

/// Declaration: parameters and roles.
ComponentSpec allConnectedToSpec();

/// The geometry, registered under the spec's id.
RelationImpl allConnectedToImpl();

}  // namespace fclass

// room_for_sitter: whole-object test that a seat, its back and its support leave room for a sitting
// person's body and legs (paper 3.4).
#pragma once

#include "engine/model/component_spec.h"
#include "engine/relations/relation.h"

namespace fclass {

/// Declaration: parameters and roles.
ComponentSpec roomForSitterSpec();

/// The geometry, registered under the spec's id.
RelationImpl roomForSitterImpl();

}  // namespace fclass

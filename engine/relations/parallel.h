// parallel: two parts whose directions are parallel.
#pragma once

#include "engine/model/component_spec.h"
#include "engine/relations/relation.h"

namespace fclass {

/// Declaration: parameters and roles.
ComponentSpec parallelSpec();

/// The geometry, registered under the spec's id.
RelationImpl parallelImpl();

}  // namespace fclass

// above: the first part lies higher than the second.
#pragma once

#include "engine/model/component_spec.h"
#include "engine/relations/relation.h"

namespace fclass {

/// Declaration: parameters and roles.
ComponentSpec aboveSpec();

/// The geometry, registered under the spec's id.
RelationImpl aboveImpl();

}  // namespace fclass

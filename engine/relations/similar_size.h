// similar_size: two parts of similar area and extent.
#pragma once

#include "engine/model/component_spec.h"
#include "engine/relations/relation.h"

namespace fclass {

/// Declaration: parameters and roles.
ComponentSpec similarSizeSpec();

/// The geometry, registered under the spec's id.
RelationImpl similarSizeImpl();

}  // namespace fclass

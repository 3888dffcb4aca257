// clear_above: whole-object test that nothing stands on a surface (paper 5.5: an object put on the
// seat).
#pragma once

#include "engine/model/component_spec.h"
#include "engine/relations/relation.h"

namespace fclass {

/// Declaration: parameters and roles.
ComponentSpec clearAboveSpec();

/// The geometry, registered under the spec's id.
RelationImpl clearAboveImpl();

}  // namespace fclass

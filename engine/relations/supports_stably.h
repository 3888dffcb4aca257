// supports_stably: the first part holds the second up stably: the supported part's centre lies over
// the support polygon (paper 4.3.1).
#pragma once

#include "engine/model/component_spec.h"
#include "engine/relations/relation.h"

namespace fclass {

/// Declaration: parameters and roles.
ComponentSpec supportsStablySpec();

/// The geometry, registered under the spec's id.
RelationImpl supportsStablyImpl();

}  // namespace fclass

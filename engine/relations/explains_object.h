// explains_object: whole-object test that the found functional parts account for most of
// the object: a lone stick explains an object only when the stick is all there is (not
// one leg of a four-legged seat).
#pragma once

#include "engine/model/component_spec.h"
#include "engine/relations/relation.h"

namespace fclass {

/// Declaration: parameters and roles.
ComponentSpec explainsObjectSpec();

/// The measurement, registered under the spec's id.
RelationImpl explainsObjectImpl();

}  // namespace fclass

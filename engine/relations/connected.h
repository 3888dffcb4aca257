// connected: two parts that touch; an occluded adjacency counts as the hypothesis that they touch
// unseen (paper 4.1, 5.1).
#pragma once

#include "engine/model/component_spec.h"

namespace fclass {

/// Declaration: parameters and roles.
ComponentSpec connectedSpec();

}  // namespace fclass

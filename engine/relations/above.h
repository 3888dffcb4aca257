// above: the first part lies higher than the second.
#pragma once

#include "engine/model/component_spec.h"

namespace fclass {

/// Declaration: parameters and roles.
ComponentSpec aboveSpec();

}  // namespace fclass

// supports_stably: the first part holds the second up stably: the supported part's centre lies over
// the support polygon (paper 4.3.1).
#pragma once

#include "engine/model/component_spec.h"

namespace fclass {

/// Declaration: parameters and roles.
ComponentSpec supportsStablySpec();

}  // namespace fclass

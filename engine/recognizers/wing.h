// wing: a plate attached to a central part (paper 4.3.1).
#pragma once

#include "engine/model/component_spec.h"
#include "engine/recognizers/recognizer.h"

namespace fclass {

/// Declaration: parameters, realizations, cues. Reads attachment; writes nothing.
ComponentSpec wingSpec();

/// The geometry (see the .cpp for the tests and measurements), registered by id.
RecognizerImpl wingImpl();

/// Why plate `p` cannot be a wing attached to `attachment` (empty: it can): it must be a
/// plate, deformed at most `max_deformation`, not one of the attachment's parts, and
/// (when `attachment` is not empty) connected to it within `max_gap` or by occlusion.
std::string wingObstacle(const SegmentedScan& scan, const PrimitivePart& p,
                         const std::vector<int>& attachment, double max_deformation,
                         double max_gap);

}  // namespace fclass

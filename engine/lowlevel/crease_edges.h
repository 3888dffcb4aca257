// Crease edges: normal discontinuities (where two surfaces meet at an angle).
#pragma once

#include <cstdint>
#include <vector>

#include "engine/lowlevel/low_level_options.h"

namespace fclass {

/// Sets kCreaseEdge in `flags` for every masked point whose surface variation exceeds
/// `crease_curvature`: its neighbourhood spans a fold, a corner or a sharp bend, so the
/// normal is discontinuous there. Points without a normal are left alone.
void markCreaseEdges(const std::vector<float>& curvature, const std::vector<char>& mask,
                     const LowLevelOptions& options, std::vector<std::uint8_t>* flags);

}  // namespace fclass

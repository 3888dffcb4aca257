// Jump edges: depth discontinuities between neighbouring points.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/io/scan.h"
#include "engine/lowlevel/low_level_options.h"
#include "engine/lowlevel/neighbourhood.h"

namespace fclass {

/// True when neighbours at ranges ra and rb (m), `steps` pixels apart, are separated by
/// a depth jump: |ra − rb| > depthThreshold(jump_threshold_*, min(ra, rb)) · steps.
inline bool isDepthJump(const LowLevelOptions& options, float ra, float rb, int steps = 1) {
  const double r = ra < rb ? ra : rb;
  const double d = static_cast<double>(ra) - rb;
  return (d < 0 ? -d : d) >
         depthThreshold(options.jump_threshold_base, options.jump_threshold_factor, r) * steps;
}

/// Sets kJumpEdge in `flags` for every masked point with a depth jump to one of its
/// direct neighbours (4-neighbours on grids, the k-NN graph otherwise). Holes next to
/// a point are not jumps.
void markJumpEdges(const std::vector<float>& ranges, const std::vector<char>& mask,
                   const Neighbourhood& neighbours, const LowLevelOptions& options,
                   std::vector<std::uint8_t>* flags);

}  // namespace fclass

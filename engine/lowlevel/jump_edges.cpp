#include "engine/lowlevel/jump_edges.h"

#include <algorithm>
#include <cmath>

#include "engine/lowlevel/low_level_result.h"

namespace fclass {

bool isDepthJump(const LowLevelOptions& options, float ra, float rb, int steps) {
  const double t =
      depthThreshold(options.jump_threshold_base, options.jump_threshold_factor, std::min(ra, rb));
  return std::abs(static_cast<double>(ra) - rb) > t * steps;
}

void markJumpEdges(const std::vector<float>& ranges, const std::vector<char>& mask,
                   const Neighbourhood& neighbours, const LowLevelOptions& options,
                   std::vector<std::uint8_t>* flags) {
  for (std::size_t i = 0; i < mask.size(); ++i) {
    if (!mask[i]) continue;
    bool jump = false;
    neighbours.forEachDirect(static_cast<int>(i), [&](int j, int steps) {
      if (isDepthJump(options, ranges[i], ranges[j], steps)) jump = true;
    });
    if (jump) (*flags)[i] |= kJumpEdge;
  }
}

}  // namespace fclass

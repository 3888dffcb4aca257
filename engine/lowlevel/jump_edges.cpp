#include "engine/lowlevel/jump_edges.h"

#include <algorithm>
#include <cmath>

#include "engine/lowlevel/low_level_result.h"

namespace fclass {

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

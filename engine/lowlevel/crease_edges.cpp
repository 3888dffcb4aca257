#include "engine/lowlevel/crease_edges.h"

#include "engine/lowlevel/low_level_result.h"

namespace fclass {

void markCreaseEdges(const std::vector<float>& curvature, const std::vector<char>& mask,
                     const LowLevelOptions& options, std::vector<std::uint8_t>* flags) {
  const float threshold = static_cast<float>(options.crease_curvature);
  for (std::size_t i = 0; i < mask.size(); ++i)
    if (mask[i] && curvature[i] > threshold) (*flags)[i] |= kCreaseEdge;
}

}  // namespace fclass

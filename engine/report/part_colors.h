// The palette of segmentation pictures and coloured point clouds.
//
// Part i gets kPartPalette[i % 12] (12 well-separated hues, ColorBrewer "Paired"
// reordered so that neighbouring ids differ strongly), darkened by 25% on every second
// pass through the palette (ids 12–23), 50% on the third, and so on. The support plane is
// grey (128, 128, 128); object/clutter points that belong to no part are light grey
// (200, 200, 200); other returns (background) are dark grey (60, 60, 60); holes black.
#pragma once

#include "engine/report/image.h"

namespace fclass {

inline constexpr Rgb kGroundColor{128, 128, 128};
inline constexpr Rgb kUnassignedColor{200, 200, 200};
inline constexpr Rgb kBackgroundColor{60, 60, 60};
inline constexpr Rgb kHoleColor{0, 0, 0};

/// The colour of part `id` (≥ 0); negative ids give kUnassignedColor.
Rgb partColor(int id);

}  // namespace fclass

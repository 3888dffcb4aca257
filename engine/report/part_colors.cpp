#include "engine/report/part_colors.h"

#include <algorithm>

namespace fclass {
namespace {

constexpr Rgb kPartPalette[12] = {
    {227, 26, 28},    // red
    {31, 120, 180},   // blue
    {51, 160, 44},    // green
    {255, 127, 0},    // orange
    {106, 61, 154},   // purple
    {177, 89, 40},    // brown
    {251, 154, 153},  // pink
    {166, 206, 227},  // light blue
    {178, 223, 138},  // light green
    {253, 191, 111},  // light orange
    {202, 178, 214},  // lavender
    {255, 255, 153},  // yellow
};

}  // namespace

Rgb partColor(int id) {
  if (id < 0) return kUnassignedColor;
  const Rgb base = kPartPalette[id % 12];
  const int pass = std::min(3, id / 12);
  const double f = 1.0 - 0.25 * pass;
  return {static_cast<std::uint8_t>(base.r * f), static_cast<std::uint8_t>(base.g * f),
          static_cast<std::uint8_t>(base.b * f)};
}

}  // namespace fclass
